"""Independent reference geometry for the tests (numpy only): shoelace
areas and the clipping of a convex polygon by a half-plane."""
import numpy as np


def polygon_area(xy) -> float:
    """Signed area of a polygon (n, 2), positive counter-clockwise."""
    x, y = np.asarray(xy, dtype=float).T
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def clip_halfplane(xy, normal, d) -> np.ndarray:
    """The part of a convex polygon in {x : normal . x <= d}."""
    xy = np.asarray(xy, dtype=float)
    side = xy @ np.asarray(normal, dtype=float) - d
    kept = []
    for i in range(len(xy)):
        j = (i + 1) % len(xy)
        if side[i] <= 0:
            kept.append(xy[i])
        if (side[i] < 0 < side[j]) or (side[j] < 0 < side[i]):
            t = side[i] / (side[i] - side[j])
            kept.append(xy[i] + t * (xy[j] - xy[i]))
    return np.array(kept).reshape(-1, 2)


def square(i: int, j: int, size: float = 1.0) -> np.ndarray:
    """The counter-clockwise square [i, i + 1] x [j, j + 1] times `size`."""
    return size * np.array([[i, j], [i + 1, j], [i + 1, j + 1], [i, j + 1]], dtype=float)
