"""Decoding a RAW / DAT byte stream that arrives in packets (a pipe, a socket, a file
still being written), with or without its ``%`` header.

:class:`StreamDecoder` holds back the first bytes until the header is complete (or the
first byte says there is none), then decodes every packet with :class:`EventReader`'s
own decoder, whose state carries across packets: a word split between two packets is
reassembled, EVT 3.0's time and row state survive a packet boundary. After a break in the
stream (a reconnect) :meth:`restart` drops the incomplete word, forgets the decoder's
state, and skips a header that the new connection may send again.
"""
from __future__ import annotations

import io

from .array import EventArray
from .formats.common import EventFormatError
from .formats.header import HEADER_LIMIT
from .io import EventReader


def header_length(prefix: bytes | bytearray) -> int | None:
    """Bytes the ``%`` header at the start of `prefix` takes, once they have all arrived:
    0 when the first byte is not ``%``; None while the header may go on (no complete line
    that ends it yet). The header ends after a ``% end`` line or before the first line
    that does not start with ``%``, as :func:`events.formats.header.read_header` reads it."""
    pos = 0
    while pos < len(prefix):
        if prefix[pos] != 0x25:  # '%'
            return pos
        nl = prefix.find(b"\n", pos)
        if nl < 0:
            break
        if bytes(prefix[pos + 1:nl]).strip().lower() == b"end":
            return nl + 1
        pos = nl + 1
    if pos > HEADER_LIMIT:
        return pos  # let the reader raise on a header that never ends
    return None


class StreamDecoder:
    """Events of one live RAW / DAT stream, packet by packet.

    format: the encoding when the stream may come without a header (``evt3`` ...; a
    headed stream names its own); resolution: (w, h) overriding what the header states.
    name: how errors name the stream. After the header is read, ``width``, ``height``,
    ``format`` and ``stats`` (:class:`~events.formats.common.DecodeStats`) are the
    reader's.
    """

    def __init__(self, format: str | None = None, resolution=None, name: str = "<stream>"):
        self.format_hint, self.resolution, self.name = format, resolution, name
        self.reader: EventReader | None = None
        self._prefix = bytearray()
        self._skip_header = False

    def feed(self, data: bytes, final: bool = False) -> list[EventArray]:
        """The events that `data`, the next bytes of the stream, complete (maybe none);
        final: no more bytes will come (see :meth:`finish`)."""
        if self.reader is None or self._skip_header:
            self._prefix += data
            end = header_length(self._prefix)
            # A DAT stream's event type and size follow its header: wait for a whole word.
            if end is None or (len(self._prefix) < end + 8 and not final):
                return []
            prefix, self._prefix = bytes(self._prefix), bytearray()
            if self.reader is None:
                self._open(prefix, end)
                data = prefix[self.reader.data_offset:]
            else:  # a header sent again after a reconnect: the first one stands
                self._skip_header = False
                data = prefix[end:]
        return list(self.reader.feed(data)) if data else []

    def _open(self, prefix: bytes, end: int) -> None:
        if end == 0 and self.format_hint is None:
            raise EventFormatError(self.name, 0, "stream has no '%' header: name its encoding "
                                   "(--format evt3, evt2, evt21 or dat)")
        f = io.BytesIO(prefix)
        f.name = self.name
        self.reader = EventReader(f, format=self.format_hint if end == 0 else None,
                                  resolution=self.resolution)
        if self.reader.format not in ("evt3", "evt2", "evt21", "evt21_legacy", "dat"):
            raise EventFormatError(self.name, 0, f"a live stream must be RAW (EVT 2 / 2.1 / 3) or "
                                   f"DAT, not {self.reader.format}")

    @property
    def ready(self) -> bool:
        """Whether the header is read (width, height, format known)."""
        return self.reader is not None

    def restart(self) -> None:
        """A break in the stream: the next bytes start afresh (see the module docstring)."""
        if self.reader is not None:
            self.reader.restart_decoder()
            self._skip_header = True
        else:
            self._prefix = bytearray()

    def finish(self) -> list[EventArray]:
        """The stream ended: the events of a stream shorter than a word after its header;
        an incomplete last word is counted and dropped."""
        out = []
        if self._prefix and header_length(self._prefix) is not None:
            out = self.feed(b"", final=True)
        if self.reader is not None:
            self.reader.drop_partial_word()
        return out

    @property
    def stats(self):
        return self.reader.stats if self.reader is not None else None

    def __getattr__(self, name):
        if name in ("width", "height", "format", "header", "resolution_source"):
            if self.reader is None:
                raise AttributeError(f"{name}: the stream's header has not arrived yet")
            return getattr(self.reader, name)
        raise AttributeError(name)
