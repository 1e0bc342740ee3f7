"""Reading the dataset layout (README, "Synthetic data"): numpy, events and calibration
only, never torch, so every stage can read the data. ``sim`` writes it, this reads it.

* :func:`load_dataset` -> :class:`Dataset` (``names(split, part)``, ``sequence(name)``);
  :func:`list_sequences`;
* :func:`load_sequence` -> :class:`Sequence` (left / right events, labels, meta);
  :func:`load_labels`; :func:`sequence_files`, :func:`event_file` for a bare folder;
* :class:`DatasetError` (a ValueError naming the file and key), the ``STATUS_*`` codes.
"""
from .layout import (EVENT_SUFFIXES, LABEL_KEYS, STATUS_INTERPOLATED, STATUS_INVALID, STATUS_ORIGINAL, VIEWS,
                     Dataset, DatasetError, Sequence, event_file, list_sequences, load_dataset, load_labels,
                     load_sequence, sequence_files)

__all__ = ["EVENT_SUFFIXES", "LABEL_KEYS", "STATUS_INTERPOLATED", "STATUS_INVALID", "STATUS_ORIGINAL", "VIEWS",
           "Dataset", "DatasetError", "Sequence", "event_file", "list_sequences", "load_dataset", "load_labels",
           "load_sequence", "sequence_files"]
