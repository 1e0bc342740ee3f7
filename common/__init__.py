"""What every stage shares and nothing else owns: the atomic file writer and the output
rule, file hashes, the command-line helper and the CPU's description. Standard library
only, so any package may import it."""
from .atomic import atomic_path, atomic_save_figure, atomic_write_bytes, atomic_write_text, file_sha256
from .cli import UsageError, add_verb, make_parser, run_cli
from .machine import cpu_flags, cpu_model
from .outputs import OutputError, check_output_file, check_output_folder, folder_output, same_file
from .version import __version__

__all__ = ["__version__", "OutputError", "UsageError", "add_verb", "atomic_path", "atomic_save_figure",
           "atomic_write_bytes",
           "atomic_write_text", "check_output_file", "check_output_folder", "cpu_flags", "cpu_model", "file_sha256",
           "folder_output", "make_parser", "run_cli", "same_file"]
