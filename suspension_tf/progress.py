"""Progress bars for long runs: tqdm (``tqdm.auto``, so a widget in Jupyter), or nothing."""

from __future__ import annotations

import sys

__all__ = ["progress_bar"]


class _Silent:
    """The no-op bar used when progress is off."""

    def update(self, n=1):
        pass

    def close(self):
        pass


def progress_bar(total, enabled=None, unit="step", auto_min=None, desc=None):
    """A tqdm bar on stderr with rate and ETA, or a silent stand-in.

    Parameters
    ----------
    total : int
        Units of work in all.
    enabled : bool, optional
        True or False to force; None: on when stderr is a terminal and ``total`` is at least
        ``auto_min`` (always, if ``auto_min`` is None).
    unit : str, optional
        What one unit of work is, for the rate ("design", "step").
    desc : str, optional
        Label in front of the bar.
    """
    if enabled is None:
        enabled = sys.stderr.isatty() and auto_min is not None and total >= auto_min
    if not enabled:
        return _Silent()
    from tqdm.auto import tqdm

    return tqdm(total=total, unit=unit, unit_scale=True, file=sys.stderr, desc=desc,
                dynamic_ncols=True, smoothing=0.1)  # fmt: skip
