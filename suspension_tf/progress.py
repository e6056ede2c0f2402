"""Progress bars for long runs: tqdm (``tqdm.auto``, so a widget in Jupyter), or nothing."""

from __future__ import annotations

import sys
import time

__all__ = ["LineProgress", "progress_bar"]


class _Silent:
    """The no-op bar used when progress is off."""

    def update(self, n=1):
        pass

    def close(self):
        pass


class LineProgress:
    """Progress for a stderr that is not a terminal (a log, a CI run): a plain line every
    ``every`` seconds (the first after that long, so short runs print nothing)."""

    def __init__(self, total, unit="step", desc=None, every=5.0, stream=None):
        self.total, self.unit, self.desc, self.every = total, unit, desc or "progress", every
        self.stream = sys.stderr if stream is None else stream
        self.done = 0
        self.start = self.last = time.perf_counter()

    def update(self, n=1):
        self.done += n
        now = time.perf_counter()
        if now - self.last >= self.every:
            self.last = now
            rate = self.done / max(now - self.start, 1e-9)
            eta = (self.total - self.done) / rate if rate > 0 else float("inf")
            self.stream.write(
                f"{self.desc}: {self.done}/{self.total} {self.unit}s "
                f"({100.0 * self.done / max(self.total, 1):.0f} %), {rate:.3g} {self.unit}s/s, "
                f"about {eta:.0f} s to go\n"
            )
            self.stream.flush()

    def close(self):
        pass


def progress_bar(total, enabled=None, unit="step", auto_min=None, desc=None):
    """A tqdm bar on stderr with rate and ETA, lines in a log, or a silent stand-in.

    Parameters
    ----------
    total : int
        Units of work in all.
    enabled : bool, optional
        True: a tqdm bar; False: nothing; None (automatic): when ``total`` is at least
        ``auto_min`` (always, if ``auto_min`` is None), a tqdm bar shown after the first second
        on a terminal, and elsewhere (a log file, a pipe) a :class:`LineProgress` line every
        5 s.
    unit : str, optional
        What one unit of work is, for the rate ("design", "step").
    desc : str, optional
        Label in front of the bar.
    """
    automatic = enabled is None
    if automatic:
        enabled = auto_min is None or total >= auto_min
    if not enabled:
        return _Silent()
    if automatic and not sys.stderr.isatty():
        return LineProgress(total, unit=unit, desc=desc)
    from tqdm.auto import tqdm

    return tqdm(total=total, unit=unit, unit_scale=True, file=sys.stderr, desc=desc,
                dynamic_ncols=True, smoothing=0.1, delay=1.0 if automatic else 0.0)  # fmt: skip
