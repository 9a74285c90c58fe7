"""A design's faces: the outline cut along its real hinges, the tree of faces those hinges join, and each
face in triangles (for the simulation's convex pieces)."""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Fold:
    """A real hinge between two faces: parent and child are face indices, a and b its ends (design frame)."""
    parent: int
    child: int
    a: tuple
    b: tuple


@dataclass(frozen=True)
class FaceTree:
    faces: tuple    # each a clockwise polygon, ((x, y), ...)
    root: int       # the largest face
    folds: tuple    # Fold, parents before children

    def face_of(self, point):
        """The index of the face holding a point of the design plane (None outside every face)."""
        for index, polygon in enumerate(self.faces):
            if contains(np.asarray(polygon), np.asarray(point, float)):
                return index
        return None


def contains(polygon, q):
    inside = False
    for i in range(len(polygon)):
        (x1, y1), (x2, y2) = polygon[i - 1], polygon[i]
        if (y1 > q[1]) != (y2 > q[1]) and q[0] < (x2 - x1) * (q[1] - y1) / (y2 - y1) + x1:
            inside = not inside
    return inside


def signed_area(polygon):
    p = np.asarray(polygon, float)
    return 0.5 * float(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))


def _with_points_on_sides(outline, points):
    """The outline with every point of `points` that lies on a side (not at a vertex) made a vertex."""
    vertices = [tuple(v) for v in outline]
    for q in points:
        q = np.asarray(q, float)
        if min(np.hypot(*(q - np.asarray(v))) for v in vertices) < 1e-9:
            continue
        for i in range(len(vertices)):
            a, b = np.asarray(vertices[i]), np.asarray(vertices[(i + 1) % len(vertices)])
            t = np.dot(q - a, b - a) / np.dot(b - a, b - a)
            if 0 < t < 1 and np.linalg.norm(a + t * (b - a) - q) < 1e-9:
                vertices.insert(i + 1, tuple(q))
                break
    return vertices


def _index_of(vertices, q):
    return int(np.argmin([np.hypot(v[0] - q[0], v[1] - q[1]) for v in vertices]))


def face_tree(design):
    hinges = design.hinges
    vertices = _with_points_on_sides(design.outline, [end for h in hinges for end in (h.a, h.b)])
    faces = [list(range(len(vertices)))]
    cuts = []
    for hinge in hinges:
        i, j = _index_of(vertices, hinge.a), _index_of(vertices, hinge.b)
        middle = 0.5 * (np.asarray(hinge.a) + np.asarray(hinge.b))
        for f, cycle in enumerate(faces):
            if i in cycle and j in cycle and contains(np.asarray([vertices[k] for k in cycle]), middle):
                p, q = cycle.index(i), cycle.index(j)
                if p > q:
                    p, q = q, p
                faces[f] = cycle[p:q + 1]
                faces.append(cycle[q:] + cycle[:p + 1])
                cuts.append((hinge, f, len(faces) - 1))
                break
        else:
            raise ValueError(f"box design {design.name}: hinge {hinge.a} - {hinge.b} cuts no face in two")
    polygons = [tuple(vertices[k] for k in cycle) for cycle in faces]
    # Which faces each hinge joins, now that every cut is made.
    joined = []
    for hinge, _, _ in cuts:
        middle = 0.5 * (np.asarray(hinge.a) + np.asarray(hinge.b))
        normal = np.array([-(hinge.b[1] - hinge.a[1]), hinge.b[0] - hinge.a[0]])
        normal = 1e-4 * normal / np.linalg.norm(normal)
        sides = [next(f for f, poly in enumerate(polygons) if contains(np.asarray(poly), middle + s * normal)) for s in (1, -1)]
        joined.append((hinge, sides))
    root = int(np.argmax([abs(signed_area(p)) for p in polygons]))
    folds, reached = [], {root}
    while len(reached) < len(polygons):
        grown = False
        for hinge, (left, right) in joined:
            for parent, child in ((left, right), (right, left)):
                if parent in reached and child not in reached:
                    folds.append(Fold(parent, child, hinge.a, hinge.b))
                    reached.add(child)
                    grown = True
        if not grown:
            raise ValueError(f"box design {design.name}: some faces are joined to no other")
    return FaceTree(tuple(polygons), root, tuple(folds))


def _in_triangle(a, b, c, q):
    """Whether q is inside the clockwise triangle a, b, c or on its sides (but not one of its corners)."""
    if min(np.hypot(*(q - p)) for p in (a, b, c)) < 1e-12:
        return False

    def turn(p, r):
        return (r[0] - p[0]) * (q[1] - p[1]) - (r[1] - p[1]) * (q[0] - p[0])
    return turn(a, b) <= 1e-12 and turn(b, c) <= 1e-12 and turn(c, a) <= 1e-12


def triangles(polygon):
    """Ear clipping of a simple clockwise polygon: index triples, each triangle clockwise."""
    points = np.asarray(polygon, float)
    remaining = list(range(len(points)))

    out = []
    while len(remaining) > 3:
        for k in range(len(remaining)):
            i, j, l = remaining[k - 1], remaining[k], remaining[(k + 1) % len(remaining)]
            a, b, c = points[i], points[j], points[l]
            turn = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
            if abs(turn) < 1e-12:   # the middle of a straight stretch adds nothing to the shape
                remaining.pop(k)
                break
            if turn > 0:   # clockwise polygon: a convex vertex turns right (negative)
                continue
            if any(_in_triangle(a, b, c, points[m]) for m in remaining if m not in (i, j, l)):
                continue
            out.append((i, j, l))
            remaining.pop(k)
            break
        else:
            raise ValueError("a face polygon cannot be cut into triangles (is it simple and clockwise?)")
    out.append(tuple(remaining))
    return out
