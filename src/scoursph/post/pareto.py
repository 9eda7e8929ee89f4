"""The Pareto front of cost against error: the runs no other run beats on both."""
import numpy as np


def pareto_front(cost, error) -> np.ndarray:
    """Boolean mask of the points (cost, error) that no other point dominates (another point
    at most as costly and at most as wrong, better in one). NaN errors are never on it."""
    cost = np.asarray(cost, dtype=float)
    error = np.asarray(error, dtype=float)
    on = np.isfinite(error) & np.isfinite(cost)
    for i in np.flatnonzero(on):
        others = (cost <= cost[i]) & (error <= error[i]) & ((cost < cost[i]) | (error < error[i]))
        if np.any(others & np.isfinite(error)):
            on[i] = False
    return on
