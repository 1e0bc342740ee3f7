"""Byte transports of a live event stream, named as on the command line.

==================================  ============================================================
spec                                reads
==================================  ============================================================
``fifo:PATH``                       a named pipe (or any readable file) until its writer closes
``-``                               standard input, until it closes
``tcp://HOST:PORT``                 connects to a server that sends the stream; reconnects
``tcp-listen://HOST:PORT``          waits for the sender to connect; accepts it again after a
                                    disconnect (``PORT`` 0: any free port, see ``address``)
``follow:PATH``                     a file still being written, as ``tail -F`` follows it: new
                                    bytes as they land, reopened when it is replaced or truncated
==================================  ============================================================

A reader is a context manager whose :meth:`Transport.packets` yields the bytes as they
arrive, and a :class:`Break` where the stream broke and resumed (a reconnect, a replaced
file), so that the decoder can start afresh there. It ends when the stream ends (a pipe's
writer closed), when :meth:`Transport.stop` is called (from another thread), or when
nothing arrived for ``idle_timeout_s`` (TCP and follow: a sender that never comes back).
Every wait polls in steps of ``POLL_S`` so that ``stop`` takes effect at once.

:func:`open_sender` is the other end (for ``python -m events play``): ``fifo:PATH``,
``-`` (standard output), ``tcp://HOST:PORT`` (connects), ``tcp-listen://HOST:PORT``
(waits for the reader to connect), with :meth:`Sender.reconnect` for a disconnect fault.
"""
from __future__ import annotations

import os
import select
import socket
import stat
import sys
import threading
import time
from abc import ABC, abstractmethod
from collections.abc import Iterator
from dataclasses import dataclass

POLL_S = 0.05
READ_BYTES = 1 << 16
SCHEMES = ("fifo:", "follow:", "tcp://", "tcp-listen://")


class TransportError(ValueError):
    """A spec that names no transport, or a stream that cannot be opened (names it)."""


@dataclass(frozen=True)
class Break:
    """The stream broke here and resumed: why (``disconnected``, ``replaced``, ``truncated``)
    and how long no bytes came (s, wall clock)."""

    reason: str
    gap_s: float = 0.0


def is_live(spec: str) -> bool:
    """Whether an input names a live transport rather than a file."""
    return spec == "-" or any(str(spec).startswith(s) for s in SCHEMES)


def _host_port(spec: str, scheme: str) -> tuple[str, int]:
    rest = spec[len(scheme):]
    host, sep, port = rest.rpartition(":")
    if not sep or not host or not port.isdigit() or not 0 <= int(port) < 65536:
        raise TransportError(f"{spec}: expected {scheme}HOST:PORT (e.g. {scheme}127.0.0.1:5000)")
    return host, int(port)


class Transport(ABC):
    """One live input: iterate :meth:`packets`; :meth:`stop` ends it from another thread."""

    def __init__(self, spec: str, idle_timeout_s: float = 10.0):
        if not idle_timeout_s > 0:
            raise TransportError(f"{spec}: idle timeout {idle_timeout_s!r} s must be > 0")
        self.spec, self.idle_timeout_s = spec, float(idle_timeout_s)
        self._stop = threading.Event()
        self.ended_by: str | None = None   # "end of stream", "idle", "stopped"
        self.breaks = 0

    def stop(self) -> None:
        self._stop.set()

    @abstractmethod
    def packets(self) -> Iterator[bytes | Break]:
        """Bytes as they arrive, and a :class:`Break` where the stream resumed after one."""

    def close(self) -> None:
        self.stop()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _wait_readable(self, fd) -> bool:
        """Poll fd until readable (True) or stopped (False)."""
        while not self._stop.is_set():
            ready, _, _ = select.select([fd], [], [], POLL_S)
            if ready:
                return True
        self.ended_by = "stopped"
        return False


class PipeTransport(Transport):
    """``fifo:PATH`` or ``-``: bytes until the writer closes (a FIFO opened before its
    writer waits for it, up to the idle timeout)."""

    def __init__(self, spec: str, idle_timeout_s: float = 10.0):
        super().__init__(spec, idle_timeout_s)
        if spec == "-":
            self.fd, self._own = sys.stdin.fileno(), False
            return
        path = spec[len("fifo:"):]
        try:
            # Non-blocking: opening a FIFO for reading would otherwise wait for a writer here.
            self.fd, self._own = os.open(path, os.O_RDONLY | os.O_NONBLOCK), True
        except OSError as err:
            raise TransportError(f"{path}: cannot open ({err.strerror})") from None
        self._fifo = stat.S_ISFIFO(os.fstat(self.fd).st_mode)

    def packets(self):
        seen = False
        last = time.monotonic()
        while self._wait_readable(self.fd):
            try:
                data = os.read(self.fd, READ_BYTES)
            except BlockingIOError:
                continue
            if data:
                seen, last = True, time.monotonic()
                yield data
                continue
            # End of file. A FIFO without a writer yet reads as EOF too: wait for one.
            if seen or self.spec == "-" or not getattr(self, "_fifo", False):
                self.ended_by = "end of stream"
                return
            if time.monotonic() - last > self.idle_timeout_s:
                self.ended_by = "idle"
                return
            time.sleep(POLL_S)

    def close(self) -> None:
        super().close()
        if self._own and self.fd >= 0:
            os.close(self.fd)
            self.fd = -1


class TcpTransport(Transport):
    """``tcp://HOST:PORT`` (connect, and reconnect after a disconnect) or
    ``tcp-listen://HOST:PORT`` (accept, and accept again)."""

    def __init__(self, spec: str, idle_timeout_s: float = 10.0):
        super().__init__(spec, idle_timeout_s)
        self.listen = spec.startswith("tcp-listen://")
        self.host, self.port = _host_port(spec, "tcp-listen://" if self.listen else "tcp://")
        self._server = None
        if self.listen:
            try:
                self._server = socket.create_server((self.host, self.port), reuse_port=False)
            except OSError as err:
                raise TransportError(f"{spec}: cannot listen ({err.strerror or err})") from None

    @property
    def address(self) -> tuple[str, int]:
        """(host, port) listened on (the port chosen when the spec said 0)."""
        return self._server.getsockname()[:2] if self._server is not None else (self.host, self.port)

    def _connect(self, since: float):
        """A connected socket, or None (stopped, or idle since `since` for too long)."""
        while not self._stop.is_set():
            if time.monotonic() - since > self.idle_timeout_s:
                self.ended_by = "idle"
                return None
            if self.listen:
                ready, _, _ = select.select([self._server], [], [], POLL_S)
                if ready:
                    return self._server.accept()[0]
                continue
            try:
                sock = socket.create_connection((self.host, self.port), timeout=POLL_S * 4)
            except OSError:
                time.sleep(POLL_S)
                continue
            # Retrying a local port nobody listens on can connect the socket to itself.
            if sock.getsockname() == sock.getpeername():
                sock.close()
                time.sleep(POLL_S)
                continue
            return sock
        self.ended_by = "stopped"
        return None

    def packets(self):
        since = time.monotonic()
        broke_at = None
        while True:
            sock = self._connect(since)
            if sock is None:
                return
            try:
                while True:
                    ready, _, _ = select.select([sock], [], [], POLL_S)
                    if self._stop.is_set():
                        self.ended_by = "stopped"
                        return
                    if not ready:
                        if time.monotonic() - since > self.idle_timeout_s:
                            self.ended_by = "idle"
                            return
                        continue
                    try:
                        data = sock.recv(READ_BYTES)
                    except OSError:
                        data = b""
                    if not data:
                        break
                    since = time.monotonic()
                    if broke_at is not None:  # the first bytes after a reconnect: the gap is over
                        self.breaks += 1
                        yield Break("disconnected", since - broke_at)
                        broke_at = None
                    yield data
            finally:
                sock.close()
            broke_at = since = time.monotonic()

    def close(self) -> None:
        super().close()
        if self._server is not None:
            self._server.close()
            self._server = None


class FollowTransport(Transport):
    """``follow:PATH``: a growing file, reopened when replaced (new inode) or truncated."""

    def __init__(self, spec: str, idle_timeout_s: float = 10.0):
        super().__init__(spec, idle_timeout_s)
        self.path = spec[len("follow:"):]
        if not self.path:
            raise TransportError(f"{spec}: expected follow:PATH")

    def packets(self):
        f, ino, since = None, None, time.monotonic()
        try:
            while not self._stop.is_set():
                if f is None:
                    try:
                        f = open(self.path, "rb")
                        ino = os.fstat(f.fileno()).st_ino
                    except FileNotFoundError:
                        f = None
                if f is not None:
                    data = f.read(READ_BYTES)
                    if data:
                        since = time.monotonic()
                        yield data
                        continue
                    try:
                        st = os.stat(self.path)
                    except FileNotFoundError:
                        st = None
                    why = None
                    if st is not None and st.st_ino != ino:
                        why = "replaced"
                    elif st is not None and st.st_size < f.tell():
                        why = "truncated"
                    if why:
                        f.close()
                        f = None
                        self.breaks += 1
                        yield Break(why, time.monotonic() - since)
                        continue
                if time.monotonic() - since > self.idle_timeout_s:
                    self.ended_by = "idle"
                    return
                time.sleep(POLL_S)
            self.ended_by = "stopped"
        finally:
            if f is not None:
                f.close()


def open_transport(spec: str, idle_timeout_s: float = 10.0) -> Transport:
    """The reader a spec names (see the module docstring); TransportError otherwise."""
    spec = str(spec)
    if spec == "-" or spec.startswith("fifo:"):
        return PipeTransport(spec, idle_timeout_s)
    if spec.startswith(("tcp://", "tcp-listen://")):
        return TcpTransport(spec, idle_timeout_s)
    if spec.startswith("follow:"):
        return FollowTransport(spec, idle_timeout_s)
    raise TransportError(f"{spec}: not a live input (expected one of -, " + ", ".join(s + "..." for s in SCHEMES) + ")")


# -- the sending end -------------------------------------------------------------------


class Sender:
    """The sending end of ``fifo:PATH``, ``-``, ``tcp://HOST:PORT`` (connect) or
    ``tcp-listen://HOST:PORT`` (accept one reader): :meth:`send` bytes,
    :meth:`reconnect` (close, then open again), :meth:`close`. A reader that went away
    raises BrokenPipeError from :meth:`send`."""

    def __init__(self, spec: str, timeout_s: float = 30.0):
        self.spec, self.timeout_s = str(spec), float(timeout_s)
        self._server = self._sock = self._fd = None
        if self.spec.startswith("tcp-listen://"):
            host, port = _host_port(self.spec, "tcp-listen://")
            self._server = socket.create_server((host, port))
        elif self.spec.startswith("tcp://"):
            self._addr = _host_port(self.spec, "tcp://")
        elif self.spec != "-" and not self.spec.startswith("fifo:"):
            raise TransportError(f"{self.spec}: --to expects tcp://HOST:PORT, tcp-listen://HOST:PORT, "
                                 "fifo:PATH or -")
        self.open()

    @property
    def address(self):
        return self._server.getsockname()[:2] if self._server is not None else None

    def open(self) -> None:
        deadline = time.monotonic() + self.timeout_s
        if self._server is not None:
            self._server.settimeout(self.timeout_s)
            try:
                self._sock = self._server.accept()[0]
            except TimeoutError:
                raise TransportError(f"{self.spec}: no reader connected within {self.timeout_s:g} s") from None
        elif self.spec.startswith("tcp://"):
            while True:
                try:
                    self._sock = socket.create_connection(self._addr, timeout=1.0)
                    break
                except OSError as err:
                    if time.monotonic() > deadline:
                        raise TransportError(f"{self.spec}: cannot connect ({err})") from None
                    time.sleep(POLL_S)
        elif self.spec == "-":
            self._fd = sys.stdout.buffer.fileno()
        else:
            self._fd = os.open(self.spec[len("fifo:"):], os.O_WRONLY)  # waits for the reader

    def send(self, data: bytes) -> None:
        if self._sock is not None:
            self._sock.sendall(data)
            return
        view = memoryview(data)
        while view:
            n = os.write(self._fd, view)
            view = view[n:]

    def reconnect(self, gap_s: float) -> None:
        """Close the connection, wait gap_s, open it again (a TCP fault; a pipe cannot)."""
        if self._sock is None:
            raise TransportError(f"{self.spec}: a disconnect needs a TCP stream")
        self._sock.close()
        self._sock = None
        time.sleep(gap_s)
        self.open()

    def close(self) -> None:
        if self._sock is not None:
            self._sock.close()
            self._sock = None
        if self._fd is not None and self.spec != "-":
            os.close(self._fd)
        self._fd = None
        if self._server is not None:
            self._server.close()
            self._server = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
