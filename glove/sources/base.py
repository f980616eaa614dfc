"""The one interface every glove source offers, whatever is behind it: a port, a simulation, a file.

Read the hello, then read frames; watch the link state and the counters; close. The rest of the program
opens a source from a URL (:func:`glove.sources.open_source`) and cannot tell the kinds apart.
"""

from __future__ import annotations

import enum
import logging
import threading
from abc import ABC, abstractmethod
from collections.abc import Callable, Iterator
from dataclasses import dataclass

from glove.hardware.device import GloveInfo
from glove.messages import QT_TRANSLATE_NOOP
from glove.protocol import DataFrame, DecoderCounters

log = logging.getLogger(__name__)


class LinkState(str, enum.Enum):
    """Where the link to the glove stands."""

    CONNECTING = "connecting"  # opened, no valid message yet
    CONNECTED = "connected"  # valid messages arrive
    LOST = "lost"  # the glove went away (unplugged, port error, silent); frames already read are kept
    RECONNECTING = "reconnecting"  # looking for the glove again, reopening its port
    ENDED = "ended"  # a finite source (recording, simulation) delivered its last frame
    CLOSED = "closed"  # close() was called


# The states' values as words in messages ("state connecting; ..."), marked so that the window translates them.
LINK_STATE_WORDS = (QT_TRANSLATE_NOOP("glove", "connecting"), QT_TRANSLATE_NOOP("glove", "connected"),
                    QT_TRANSLATE_NOOP("glove", "lost"), QT_TRANSLATE_NOOP("glove", "reconnecting"),
                    QT_TRANSLATE_NOOP("glove", "ended"), QT_TRANSLATE_NOOP("glove", "closed"))


@dataclass
class LinkCounters(DecoderCounters):
    """The decoder's counters plus what the source itself adds.

    Attributes
    ----------
    disconnects : times the link was lost.
    reconnects : times it came back after a loss.
    dropped : frames discarded because the reader fell further behind than the source's queue holds.
    """

    disconnects: int = 0
    reconnects: int = 0
    dropped: int = 0


class SourceError(RuntimeError):
    """A source cannot be opened or cannot deliver (bad URL, no glove, no hello)."""


class GloveChangedError(SourceError):
    """After a reconnection, another glove (or a reconfigured one) answered on the port."""

    def __init__(self, old: GloveInfo, new: GloveInfo):
        self.old, self.new = old, new
        super().__init__(
            QT_TRANSLATE_NOOP("glove", "the glove changed: {old} ({old_layout}, {old_n} IMUs) became {new} "
                                       "({new_layout}, {new_n} IMUs); start a new session").format(
                old=old.serial_number, old_layout=old.layout, old_n=old.n_imus, new=new.serial_number,
                new_layout=new.layout, new_n=new.n_imus)
        )


class Source(ABC):
    """A stream of frames from one glove.

    Subclasses call :meth:`_set_state` on every change; listeners run in the thread that changed it (for a
    serial source, its reader thread), so they must be quick and must not block: hand the state to another
    thread (a Qt signal, a queue) rather than act on it there.
    """

    def __init__(self, url: str):
        self.url = url
        self._state = LinkState.CONNECTING
        self._listeners: list[Callable[[LinkState], None]] = []
        self._state_lock = threading.Lock()

    # --- the interface ---

    @abstractmethod
    def read_hello(self, timeout_s: float = 5.0) -> GloveInfo:
        """The glove's description; waits up to ``timeout_s`` for its hello, raises :class:`SourceError`."""

    @abstractmethod
    def read(self, timeout_s: float | None = None) -> DataFrame | None:
        """The next frame, waiting at most ``timeout_s`` (None: until one comes or the source finishes).

        Returns None on timeout and once :attr:`finished`. Frames come in arrival order; none that arrived is
        dropped unless the reader falls behind the source's queue (counted in ``dropped``).
        """

    @property
    @abstractmethod
    def finished(self) -> bool:
        """True once no frame will ever come again (end of a recording, or closed)."""

    @abstractmethod
    def counters(self) -> LinkCounters:
        """A snapshot of the link counters."""

    @property
    @abstractmethod
    def glove(self) -> GloveInfo | None:
        """The glove's description once its hello arrived, else None."""

    @abstractmethod
    def close(self) -> None:
        """Stop reading and release the port or file; idempotent."""

    # --- shared behaviour ---

    @property
    def state(self) -> LinkState:
        return self._state

    def add_state_listener(self, callback: Callable[[LinkState], None]) -> None:
        """Call ``callback(state)`` on every change of :attr:`state` from now on."""
        with self._state_lock:
            self._listeners.append(callback)

    def _set_state(self, state: LinkState) -> None:
        with self._state_lock:
            if state == self._state:
                return
            self._state = state
            listeners = list(self._listeners)
        for callback in listeners:
            try:
                callback(state)
            except Exception:  # a faulty listener must not stop the reader thread
                log.exception("link state listener %r failed", callback)

    def __iter__(self) -> Iterator[DataFrame]:
        """Every frame until the source finishes (a serial source: until closed)."""
        while True:
            frame = self.read(timeout_s=0.25)
            if frame is not None:
                yield frame
            elif self.finished:
                return

    def __enter__(self) -> "Source":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
