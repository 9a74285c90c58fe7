"""amb register SOURCE TARGET: the rigid transform that maps SOURCE's points into TARGET's frame.

SOURCE and TARGET are point clouds (PLY, ASCII or binary; PCD v0.5/v0.7, ascii or binary) or a pair of
depth PNGs (16-bit, with --intrinsics fx,fy,cx,cy and --depth-scale depth units per metre, e.g. 5000 for
TUM RGB-D), back-projected into clouds. Registration is firmware_host's kd-tree ICP (FLANN for the
neighbours, libcore's solvers for the steps; registration/kdtree_icp.hpp): point-to-plane (the target's
normals are used when the file has them, estimated from neighbours otherwise) or Eq. 5.2's point-to-point.
Its defaults come from the clouds: gates halving from 32 to 2 times the target's point spacing, each stage
iterated to convergence, with Tukey weights on how far apart each pair is; --max-distance and
--min-distance replace the first and last gate. Points that are not finite are dropped and counted. --init takes 16 numbers,
row-major; --json ends the output with {"name": "register", "metrics": {...}}.
"""
import json
import math
import sys
from pathlib import Path

import numpy as np

from amb_harness.support.argument_types import at_least_one, positive_number

HELP = "register two clouds (PLY, PCD or depth PNGs) with kd-tree ICP"

PCD_TYPES = {("F", 4): "<f4", ("F", 8): "<f8", ("U", 1): "u1", ("U", 2): "<u2", ("U", 4): "<u4", ("I", 1): "i1",
             ("I", 2): "<i2", ("I", 4): "<i4"}


def numbers(text, count, option):
    """count comma-separated finite numbers, or a one-line error naming the option."""
    try:
        values = [float(x) for x in text.split(",")]
    except ValueError:
        raise SystemExit(f"amb register: {option} takes {count} comma-separated numbers, got '{text[:80]}'")
    if len(values) != count or not all(math.isfinite(v) for v in values):
        raise SystemExit(f"amb register: {option} takes {count} finite numbers, got {len(values)} in '{text[:80]}'")
    return values


def add_arguments(parser):
    parser.add_argument("source")
    parser.add_argument("target")
    parser.add_argument("--init", help="16 comma-separated numbers, the row-major 4x4 start transform")
    parser.add_argument("--method", choices=("point-to-plane", "point-to-point"), default="point-to-plane")
    parser.add_argument("--loss", choices=("tukey", "none"), default="tukey",
                        help="weights of the pairs: Tukey's biweight of how far apart they are, at each stage's gate, or none")
    parser.add_argument("--max-distance", type=positive_number,
                        help="metres, the first (coarsest) gate: pairs farther apart are outliers "
                             "(default 32 times the target's point spacing)")
    parser.add_argument("--min-distance", type=positive_number,
                        help="metres, the last (finest) gate (default 2 times the target's point spacing)")
    parser.add_argument("--max-iterations", type=at_least_one, default=30, help="per gate (default 30)")
    parser.add_argument("--intrinsics", help="fx,fy,cx,cy of depth PNGs")
    parser.add_argument("--depth-scale", type=positive_number,
                        help="depth PNG units per metre (e.g. 1000 for mm, 5000 for TUM)")
    parser.add_argument("--json", action="store_true")


def read_pcd(path):
    """(points, normals or None) of a PCD file (ascii or binary)."""
    raw = path.read_bytes()
    header = {}
    offset = 0
    while True:
        end = raw.index(b"\n", offset)
        line = raw[offset:end].decode("ascii", "replace").strip()
        offset = end + 1
        if not line or line.startswith("#"):
            continue
        key, _, value = line.partition(" ")
        header[key.upper()] = value.split()
        if key.upper() == "DATA":
            break
    try:
        names = header["FIELDS"]
        sizes = [int(s) for s in header["SIZE"]]
        types = header["TYPE"]
        counts = [int(c) for c in header.get("COUNT", ["1"] * len(names))]
        points = int(header.get("POINTS", [int(header["WIDTH"][0]) * int(header["HEIGHT"][0])])[0])
        data = header["DATA"][0]
    except (KeyError, ValueError, IndexError) as error:
        raise SystemExit(f"amb register: {path}: not a PCD header I can read ({error})")
    if data == "ascii":
        table = np.loadtxt(raw[offset:].decode("ascii").splitlines(), ndmin=2)
        columns = {}
        at = 0
        for name, count in zip(names, counts):
            columns[name] = table[:, at]
            at += count
    elif data == "binary":
        dtype = np.dtype([(name, PCD_TYPES[(t, s)], (c,)) if c > 1 else (name, PCD_TYPES[(t, s)])
                          for name, t, s, c in zip(names, types, sizes, counts)])
        table = np.frombuffer(raw, dtype, count=points, offset=offset)
        columns = {name: table[name] for name in names}
    else:
        raise SystemExit(f"amb register: {path}: PCD data '{data}' is not supported (ascii or binary)")
    if not {"x", "y", "z"} <= columns.keys():
        raise SystemExit(f"amb register: {path}: the PCD has no x, y and z fields")
    xyz = np.c_[columns["x"], columns["y"], columns["z"]].astype(np.float32)
    keep = np.all(np.isfinite(xyz), axis=1)
    normals = None
    if {"normal_x", "normal_y", "normal_z"} <= columns.keys():
        normals = np.c_[columns["normal_x"], columns["normal_y"], columns["normal_z"]].astype(np.float32)[keep]
    return xyz[keep], normals


def read_depth_png(path, intrinsics, depth_scale):
    from PIL import Image
    depth = np.asarray(Image.open(path)).astype(np.float64) / depth_scale
    fx, fy, cx, cy = intrinsics
    v, u = np.nonzero(depth > 0)
    z = depth[v, u]
    return np.c_[(u - cx) * z / fx, (v - cy) * z / fy, z].astype(np.float32), None


def read_cloud(amb_core, name, args):
    path = Path(name)
    if not path.exists():
        raise SystemExit(f"amb register: {path}: no such file")
    suffix = path.suffix.lower()
    if suffix == ".ply":
        try:
            return amb_core.read_point_cloud_ply(str(path))
        except (OSError, ValueError) as error:
            raise SystemExit(f"amb register: {error}")
    if suffix == ".pcd":
        try:
            return read_pcd(path)
        except (ValueError, KeyError, IndexError, TypeError, UnicodeDecodeError) as error:
            raise SystemExit(f"amb register: {path}: not a PCD file I can read ({str(error)[:80]})")
    if suffix == ".png":
        if not args.intrinsics or not args.depth_scale:
            raise SystemExit("amb register: depth PNGs need --intrinsics fx,fy,cx,cy and --depth-scale")
        intrinsics = numbers(args.intrinsics, 4, "--intrinsics")
        from PIL import UnidentifiedImageError
        try:
            return read_depth_png(path, intrinsics, args.depth_scale)
        except (OSError, ValueError, UnidentifiedImageError) as error:
            raise SystemExit(f"amb register: {path}: not a depth PNG I can read ({str(error)[:80]})")
    raise SystemExit(f"amb register: {path}: unknown kind of file '{suffix}' (PLY, PCD or PNG)")


def run(args):
    from amb_harness.support.build import ensure_built
    ensure_built()
    import amb_core
    source, _ = read_cloud(amb_core, args.source, args)
    target, target_normals = read_cloud(amb_core, args.target, args)
    init = np.eye(4)
    if args.init:
        init = np.array(numbers(args.init, 16, "--init")).reshape(4, 4)
    try:
        result = amb_core.register_clouds(source, target, init, method=args.method, loss=args.loss,
                                          max_distance_m=args.max_distance, min_distance_m=args.min_distance,
                                          max_iterations=args.max_iterations, target_normals=target_normals)
    except (ValueError, RuntimeError) as error:
        raise SystemExit(f"amb register: {error}")
    metrics = {"transform": result["transform"].tolist(), "residual": result["residual"],
               "inlier_fraction": result["inlier_fraction"], "iterations": result["iterations"],
               "converged": result["converged"], "point_spacing_m": result["point_spacing_m"],
               "gates_m": result["gates_m"], "source_points_invalid": result["source_points_invalid"],
               "target_points_invalid": result["target_points_invalid"]}
    for row in result["transform"]:
        print("  " + " ".join(f"{value: .6f}" for value in row))
    print(f"  residual {result['residual']:.6g} m, inliers {result['inlier_fraction']:.3f}, "
          f"{result['iterations']} iterations over gates of "
          f"{', '.join(f'{1000 * g:.3g}' for g in result['gates_m'])} mm", file=sys.stdout)
    dropped = result["source_points_invalid"] + result["target_points_invalid"]
    if dropped:
        print(f"  {result['source_points_invalid']} source and {result['target_points_invalid']} target points "
              "were not finite and were left out", file=sys.stdout)
    if args.json:
        print(json.dumps({"name": "register", "metrics": metrics}))
    if not result["converged"]:
        print(f"amb register: the last gate did not converge within {args.max_iterations} iterations", file=sys.stderr)
        return 1
    return 0
