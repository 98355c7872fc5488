"""Exceptions raised by brazilnut."""


class ConvergenceError(RuntimeError):
    """An iterative method (boundary-value solver, shooting, Newton) did not converge.

    The message names the method, the scene and what to try (a finer grid, a
    looser tolerance, or the closed form).
    """
