#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Generate an ajl-scenario/1 directory with a ray-traced jammer RSS field (Sionna RT, CPU).

Writes scenario.yaml, heights.csv, buildings.ply, field.csv and preview.png (SCENARIO_FORMAT.md).
The map frame is the scene frame; the grid origin is the lower-left corner of --area.
--jammer is repeatable: each jammer is traced alone and field.csv holds the total power (the jammers' powers
summed in mW, then the floor); --no-jammer writes `jammers: []` and a field at the floor (docs/FIELDS.md).

Environment (see docs/FIELDS.md):
  * a virtualenv with scripts/requirements-sionna.txt (Sionna RT 2.2, Mitsuba 3, Dr.Jit; no TensorFlow).
    `scripts/make_scenario.py --setup-venv` creates <repo>/.venv-sionna; afterwards the script re-executes
    itself inside that venv when run with a Python that lacks Sionna.
  * Dr.Jit's LLVM backend needs LLVM >= 16 (Debian 12's LLVM 14/15 abort with "Cannot select ... fminimum").
    On Debian 12 install libllvm19; DRJIT_LIBLLVM_PATH is set to libLLVM.so.19.1 when not already set.

Example (the command that made maps/munich_core):
  scripts/make_scenario.py --scene munich --name munich_core --out maps/munich_core \
      --area -350 -300 150 200 --jammer -180 -35 --samples 1e8 --seed 1
Several jammers (maps/munich_three_weak): --jammer -267 1 --jammer -135 -185 --jammer -283 -227 \
      --tx-power-dbm 30 --tx-power-dbm 30 --tx-power-dbm 20
"""

import argparse
import glob
import math
import os
import subprocess
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
VENV = os.path.join(REPO, ".venv-sionna")
REQUIREMENTS = os.path.join(REPO, "scripts", "requirements-sionna.txt")
VARIANT = "llvm_ad_mono_polarized"
BUILTIN_SCENES = ["munich", "etoile", "florence", "san_francisco", "simple_street_canyon",
                  "simple_street_canyon_with_cars", "box", "floor_wall", "simple_wedge"]
T0 = time.time()


def log(msg):
    """Progress line with the elapsed wall time (stderr, so stdout stays parseable)."""
    print(f"[make_scenario {time.time() - T0:7.1f} s] {msg}", file=sys.stderr, flush=True)


# ---------------------------------------------------------------------------------------------------------------
# Environment: virtualenv and LLVM


def setup_venv():
    """Create <repo>/.venv-sionna and install the pinned requirements into it."""
    if not os.path.exists(os.path.join(VENV, "bin", "python")):
        log(f"creating virtualenv {VENV}")
        subprocess.check_call([sys.executable, "-m", "venv", VENV])
    log("installing " + REQUIREMENTS)
    subprocess.check_call([os.path.join(VENV, "bin", "pip"), "install", "-r", REQUIREMENTS])
    log("virtualenv ready")


def ensure_llvm():
    """Point Dr.Jit at an LLVM it can use (>= 16) unless the user already did."""
    if os.environ.get("DRJIT_LIBLLVM_PATH"):
        return
    for pattern in ("/usr/lib/x86_64-linux-gnu/libLLVM.so.19*", "/usr/lib/x86_64-linux-gnu/libLLVM-1[6-9].so*",
                    "/usr/lib/llvm-1[6-9]/lib/libLLVM*.so*"):
        found = sorted(glob.glob(pattern))
        if found:
            os.environ["DRJIT_LIBLLVM_PATH"] = found[-1]
            return


def import_sionna_or_reexec():
    """Import Mitsuba/Sionna; re-execute inside the project venv when this Python lacks them."""
    ensure_llvm()
    try:
        import mitsuba  # noqa: F401
        import sionna.rt  # noqa: F401
        return
    except ImportError as err:
        venv_python = os.path.join(VENV, "bin", "python")
        inside = os.path.realpath(sys.prefix) == os.path.realpath(VENV)
        if os.path.exists(venv_python) and not inside:
            os.execv(venv_python, [venv_python] + sys.argv)
        sys.exit(f"make_scenario: cannot import Sionna RT ({err}).\n"
                 f"Create the virtualenv first: {sys.argv[0]} --setup-venv\n"
                 f"(or: python3 -m venv {VENV} && {VENV}/bin/pip install -r {REQUIREMENTS})")


# ---------------------------------------------------------------------------------------------------------------
# Command line


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--setup-venv", action="store_true", help="create <repo>/.venv-sionna and exit")
    p.add_argument("--scene", help="built-in Sionna scene name (%s) or a Mitsuba XML file" % ", ".join(BUILTIN_SCENES))
    p.add_argument("--name", help="scenario name (default: output directory name)")
    p.add_argument("--out", help="output directory (created)")
    p.add_argument("--area", nargs=4, type=float, metavar=("X0", "Y0", "X1", "Y1"),
                   help="map area in scene coordinates [m]; grid origin = (X0, Y0)")
    p.add_argument("--resolution", type=float, default=2.0, help="cell size [m] (default 2)")
    p.add_argument("--jammer", action="append", nargs="+", type=float, metavar="C",
                   help="X Y [Z]: jammer position [m] and optionally its height above the local ground Z [m] "
                        "(default --jammer-height); repeat for several jammers (each traced alone, powers summed "
                        "in mW)")
    p.add_argument("--no-jammer", action="store_true",
                   help="no jammer: `jammers: []` and the field at the floor in every free cell (no ray tracing)")
    p.add_argument("--jammer-height", type=float, default=3.0,
                   help="jammer height above local ground [m] (default 3; keep it off the receiver plane)")
    p.add_argument("--tx-power-dbm", action="append", type=float,
                   help="jammer EIRP [dBm] (default 30); once for all jammers or once per --jammer, same order")
    p.add_argument("--frequency-hz", type=float, default=1575.42e6, help="carrier [Hz] (default GPS L1)")
    p.add_argument("--receiver-height", type=float, default=1.5, help="above local ground [m] (default 1.5)")
    p.add_argument("--noise-variance", type=float, default=2.5, help="reading noise [dB^2] (default 2.5)")
    p.add_argument("--floor-dbm", type=float, default=-110.0, help="receiver floor [dBm] (default -110)")
    p.add_argument("--samples", type=float, default=3e7, help="rays launched from each jammer (default 3e7)")
    p.add_argument("--chunks", type=int, default=0,
                   help="split the rays into this many independent runs for progress (default: ~3e6 rays each)")
    p.add_argument("--max-depth", type=int, default=5, help="max interactions per path (default 5)")
    p.add_argument("--no-diffraction", action="store_true", help="disable wedge diffraction")
    p.add_argument("--refraction", action="store_true",
                   help="let rays pass through walls (ITU thin slabs); off by default, as in the paper's tracer")
    p.add_argument("--seed", type=int, default=1, help="ray-tracing seed (default 1)")
    p.add_argument("--surface", choices=["auto", "plane", "mesh"], default="auto",
                   help="measurement surface: plane at ground+rx height, or a mesh following the ground "
                        "(auto: mesh when the ground varies by more than --flat-tolerance)")
    p.add_argument("--flat-tolerance", type=float, default=0.2, help="ground z range treated as flat [m]")
    p.add_argument("--ground-regex", default="(?i)ground|plane|floor|terrain",
                   help="scene objects matching this are ground, not buildings")
    p.add_argument("--obstacle-height", type=float, default=0.5, help="obstacle threshold [m] (format: 0.5)")
    p.add_argument("--spike-db", type=float, default=10.0,
                   help="a cell more than this above all its free neighbours is a Monte-Carlo spike [dB]")
    p.add_argument("--hole-neighbours", type=int, default=6,
                   help="an unreached free cell with at least this many reached free neighbours is a Monte-Carlo "
                        "hole and gets their power mean (default 6; 9 disables)")
    p.add_argument("--path-check", type=int, default=0,
                   help="also compare N random lit cells (and N/3 floor cells) with exact point receivers "
                        "(PathSolver); ~0.1 s per cell (default 0 = off)")
    p.add_argument("--allow-enclosed-jammer", action="store_true",
                   help="accept a jammer outside the largest connected free region (e.g. in a courtyard)")
    p.add_argument("--source", default="", help="extra text for scenario.yaml `source`")
    args = p.parse_args(argv)
    if not args.setup_venv:
        missing = [k for k in ("scene", "out", "area") if getattr(args, k) is None]
        if args.jammer is None and not args.no_jammer:
            missing.append("jammer (or --no-jammer)")
        if missing:
            p.error("missing required options: " + ", ".join("--" + m for m in missing))
        x0, y0, x1, y1 = args.area
        if not (x1 > x0 and y1 > y0):
            p.error("--area needs X1 > X0 and Y1 > Y0")
        if args.resolution <= 0:
            p.error("--resolution must be > 0")
        args.jammers = parse_jammers(p, args)
        args.samples = int(args.samples)
        if args.name is None:
            args.name = os.path.basename(os.path.normpath(args.out))
    return args


def parse_jammers(p, args):
    """[(x, y, height above ground, tx power dBm)] from --jammer / --tx-power-dbm; [] with --no-jammer."""
    if args.no_jammer:
        if args.jammer is not None:
            p.error("--no-jammer and --jammer exclude each other")
        if args.tx_power_dbm is not None:
            p.error("--tx-power-dbm needs a --jammer (there is no jammer with --no-jammer)")
        if args.path_check > 0:
            p.error("--path-check needs a --jammer (a no-jammer field is the floor by construction)")
        return []
    powers = args.tx_power_dbm if args.tx_power_dbm is not None else [30.0]
    if len(powers) == 1:
        powers = powers * len(args.jammer)
    elif len(powers) != len(args.jammer):
        p.error(f"--tx-power-dbm given {len(powers)} times for {len(args.jammer)} --jammer: give one value for "
                f"all jammers or one per --jammer, in the same order")
    jammers = []
    for k, (pos, power) in enumerate(zip(args.jammer, powers), 1):
        if len(pos) not in (2, 3):
            p.error(f"--jammer #{k} has {len(pos)} numbers: want X Y [Z]")
        height = pos[2] if len(pos) == 3 else args.jammer_height
        if abs(height - args.receiver_height) < 0.5:
            p.error(f"--jammer #{k}: height {height} m within 0.5 m of --receiver-height: RadioMapSolver misses rays "
                    f"parallel to the measurement surface (see docs/FIELDS.md)")
        jammers.append((pos[0], pos[1], height, power))
    return jammers


# ---------------------------------------------------------------------------------------------------------------
# Geometry: scene split into ground and buildings, rasters by ray casting


class Geometry:
    """Scene meshes split into ground and buildings, with downward ray casts on the grid."""

    def __init__(self, mi, scene, ground_regex):
        import re
        rx = re.compile(ground_regex)
        self.mi = mi
        self.ground_meshes, self.building_meshes = [], []
        for name, obj in scene.objects.items():
            (self.ground_meshes if rx.search(name) else self.building_meshes).append((name, obj.mi_mesh))
        if not self.building_meshes:
            raise SystemExit("make_scenario: the scene has no building objects (all matched --ground-regex)")
        self.full = scene.mi_scene
        self.buildings = self._scene(self.building_meshes)
        self.ground = self._scene(self.ground_meshes) if self.ground_meshes else None
        bb = self.full.bbox()
        self.z_top = float(bb.max[2]) + 10.0

    def _scene(self, meshes):
        return self.mi.load_dict({"type": "scene", **{f"m{k}": m for k, (_, m) in enumerate(meshes)}})

    def cast_down(self, which, x, y):
        """z of the first surface below (x, y) from above the scene, nan where nothing is hit."""
        import numpy as np
        mi = self.mi
        o = mi.Point3f(x.astype(np.float32).ravel(), y.astype(np.float32).ravel(),
                       np.full(x.size, self.z_top, np.float32))
        si = which.ray_intersect(mi.Ray3f(o, mi.Vector3f(0, 0, -1)))
        z = np.array(si.p.z, dtype=np.float64)
        z[~np.array(si.is_valid())] = np.nan
        return z.reshape(x.shape)

    def ground_z(self, x, y):
        import numpy as np
        if self.ground is None:
            return np.zeros_like(x)
        z = self.cast_down(self.ground, x, y)
        return z

    def line_of_sight(self, src, pts):
        """True where the segment src -> pts[k] is not blocked by any scene surface."""
        import numpy as np
        mi = self.mi
        d = pts - np.asarray(src)[None, :]
        dist = np.linalg.norm(d, axis=1)
        u = d / dist[:, None]
        o = mi.Point3f(*(np.full(len(pts), float(src[k]), np.float32) for k in range(3)))
        ray = mi.Ray3f(o, mi.Vector3f(*(u[:, k].astype(np.float32) for k in range(3))))
        ray.maxt = mi.Float((dist * (1.0 - 1e-4) - 1e-3).astype(np.float32))
        return ~np.array(self.full.ray_test(ray))


def crop_building_mesh(geom, x0, y0, x1, y1):
    """Building triangles whose xy bounding box overlaps the area, vertices deduplicated per mesh."""
    import numpy as np
    verts, faces, base = [], [], 0
    for _, m in geom.building_meshes:
        v = np.array(m.vertex_positions_buffer(), dtype=np.float64).reshape(-1, 3)
        f = np.array(m.faces_buffer(), dtype=np.int64).reshape(-1, 3)
        if len(f) == 0:
            continue
        tv = v[f]
        keep = ((tv[:, :, 0].max(1) >= x0) & (tv[:, :, 0].min(1) <= x1) &
                (tv[:, :, 1].max(1) >= y0) & (tv[:, :, 1].min(1) <= y1))
        f = f[keep]
        if len(f) == 0:
            continue
        used, inv = np.unique(f.ravel(), return_inverse=True)
        verts.append(v[used])
        faces.append(inv.reshape(-1, 3) + base)
        base += len(used)
    if not verts:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
    return np.vstack(verts), np.vstack(faces)


def write_ply(path, verts, faces):
    """Binary little-endian PLY (float32 vertices, uint8 + int32 faces)."""
    import numpy as np
    with open(path, "wb") as fh:
        fh.write((f"ply\nformat binary_little_endian 1.0\ncomment ajl-scenario/1 buildings, map frame, "
                  f"metres, ground excluded\nelement vertex {len(verts)}\nproperty float x\nproperty float y\n"
                  f"property float z\nelement face {len(faces)}\nproperty list uchar int vertex_indices\n"
                  f"end_header\n").encode())
        fh.write(verts.astype("<f4").tobytes())
        rec = np.zeros(len(faces), dtype=[("n", "u1"), ("i", "<i4", 3)])
        rec["n"] = 3
        rec["i"] = faces
        fh.write(rec.tobytes())


# ---------------------------------------------------------------------------------------------------------------
# Ray tracing


def terrain_surface(mi, xe, ye, ze):
    """Measurement mesh following the ground: two triangles per cell, corner heights ze [ny+1, nx+1]."""
    import numpy as np
    ny, nx = ze.shape[0] - 1, ze.shape[1] - 1
    X, Y = np.meshgrid(xe, ye)
    v = np.stack([X.ravel(), Y.ravel(), ze.ravel()], axis=1).astype(np.float32)
    idx = np.arange((ny + 1) * (nx + 1)).reshape(ny + 1, nx + 1)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, 1:].ravel(), idx[1:, :-1].ravel()
    # Cell (i, j) gets triangles 2k and 2k+1 with k = j * nx + i (raster order).
    f = np.empty((ny * nx * 2, 3), dtype=np.uint32)
    f[0::2] = np.stack([a, b, c], axis=1)
    f[1::2] = np.stack([a, c, d], axis=1)
    mesh = mi.Mesh("ajl_measurement_surface", vertex_count=len(v), face_count=len(f),
                   has_vertex_normals=False, has_vertex_texcoords=False)
    params = mi.traverse(mesh)
    params["vertex_positions"] = mi.Float(v.ravel())
    params["faces"] = mi.UInt32(f.ravel())
    params.update()
    return mesh


def trace(args, mi, scene, grid, surface_mesh, rx_plane_z):
    """Run RadioMapSolver in chunks; returns the mean path gain per cell [ny, nx] (linear)."""
    import numpy as np
    from sionna.rt import RadioMapSolver
    nx, ny, res, x0, y0 = grid
    chunks = args.chunks if args.chunks > 0 else max(1, int(math.ceil(args.samples / 3e6)))
    per_chunk = int(math.ceil(args.samples / chunks))
    solver = RadioMapSolver()
    acc = np.zeros((ny, nx))
    kw = dict(samples_per_tx=per_chunk, max_depth=args.max_depth, los=True, specular_reflection=True,
              diffuse_reflection=False, refraction=args.refraction, diffraction=not args.no_diffraction,
              edge_diffraction=False)
    for k in range(chunks):
        t = time.time()
        if surface_mesh is None:
            rm = solver(scene, center=mi.Point3f(x0 + nx * res / 2, y0 + ny * res / 2, rx_plane_z),
                        orientation=mi.Point3f(0, 0, 0), size=mi.Point2f(nx * res, ny * res),
                        cell_size=mi.Point2f(res, res), seed=args.seed * 1000 + k, **kw)
            pg = np.array(rm.path_gain, dtype=np.float64)[0]
            if pg.shape != (ny, nx):
                raise SystemExit(f"make_scenario: radio map shape {pg.shape} != grid ({ny}, {nx})")
        else:
            rm = solver(scene, measurement_surface=surface_mesh, seed=args.seed * 1000 + k, **kw)
            tri = np.array(rm.path_gain, dtype=np.float64)[0]
            pg = 0.5 * (tri[0::2] + tri[1::2]).reshape(ny, nx)  # equal-area triangles: power mean
        acc += pg
        log(f"ray tracing chunk {k + 1}/{chunks} ({per_chunk:.2e} rays) took {time.time() - t:.1f} s, "
            f"~{(time.time() - t) * (chunks - k - 1):.0f} s left")
    return acc / chunks


# ---------------------------------------------------------------------------------------------------------------
# Post-processing: spikes, floor, validation


def neighbour_stack(a, fill):
    """The 8 neighbours of every cell as a [8, ny, nx] stack; outside the grid = fill."""
    import numpy as np
    p = np.pad(a, 1, constant_values=fill)
    ny, nx = a.shape
    return np.stack([p[1 + dj:1 + dj + ny, 1 + di:1 + di + nx]
                     for dj in (-1, 0, 1) for di in (-1, 0, 1) if (di, dj) != (0, 0)])


def remove_spikes(db, free, spike_db):
    """Replace isolated cells more than spike_db above every free neighbour by the neighbours' median."""
    import numpy as np
    v = np.where(free, db, np.nan)
    nb = neighbour_stack(v, np.nan)
    n_free = np.sum(~np.isnan(nb), axis=0)
    import warnings
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        nbmax = np.nanmax(np.where(np.isnan(nb), -np.inf, nb), axis=0)
        spike = free & np.isfinite(db) & (n_free >= 3) & (db > nbmax + spike_db)
        med = np.nanmedian(np.where(np.isinf(nb), np.nan, nb), axis=0)
    out = db.copy()
    out[spike] = np.where(np.isnan(med[spike]), -np.inf, med[spike])
    return out, int(spike.sum())


def fill_holes(db, free, min_reached):
    """Unreached free cells with at least min_reached reached free neighbours get their power mean.

    Far from the jammer a 2 m cell is crossed by fewer than one ray on average, so isolated empty cells
    inside lit regions are Monte-Carlo holes, not shadows. Shadow regions (few reached neighbours) stay empty.
    """
    import numpy as np
    v = np.where(free, db, np.nan)
    nb = neighbour_stack(v, np.nan)
    reached = np.isfinite(nb)
    n_reached = reached.sum(axis=0)
    hole = free & ~np.isfinite(db) & (n_reached >= min_reached)
    with np.errstate(divide="ignore"):
        lin = np.where(reached, 10.0 ** (np.where(reached, nb, 0.0) / 10.0), 0.0).sum(axis=0)
        mean_db = 10.0 * np.log10(lin / np.maximum(n_reached, 1))
    out = db.copy()
    out[hole] = mean_db[hole]
    return out, int(hole.sum())


def jammer_field_db(args, pg, tx_power_dbm, free):
    """One jammer's field [dBm] from its mean path gain, spikes removed and holes filled; -inf where unreached.

    No floor yet: with several jammers the floor applies to their sum (SCENARIO_FORMAT.md).
    """
    import numpy as np
    with np.errstate(divide="ignore"):
        raw_db = tx_power_dbm + 10.0 * np.log10(pg)
    unreached = free & ~np.isfinite(raw_db)
    db, n_spikes = remove_spikes(raw_db, free, args.spike_db)
    db, n_holes = fill_holes(db, free, args.hole_neighbours) if args.hole_neighbours <= 8 else (db, 0)
    return {"db": db, "unreached": unreached, "spikes": n_spikes, "holes": n_holes}


def power_sum_db(dbs, shape):
    """Incoherent sum of fields [dBm] (dBm -> mW, sum, -> dBm); -inf where every field is -inf or none is given."""
    import numpy as np
    mw = np.zeros(shape)
    for db in dbs:
        mw += np.where(np.isfinite(db), 10.0 ** (np.where(np.isfinite(db), db, 0.0) / 10.0), 0.0)
    with np.errstate(divide="ignore"):
        return 10.0 * np.log10(mw)


def at_floor_where_weaker(args, db, free):
    """The scenario field: max(db, floor) in free cells (unreached = floor), NaN in obstacles."""
    import numpy as np
    return np.where(free, np.maximum(np.where(np.isfinite(db), db, args.floor_dbm), args.floor_dbm), np.nan)


def peak_check(args, X, Y, field_db, free, in_f, jams, powers, comps, radius_m=10.0):
    """Every jammer must be a visible peak of the total: over the cells of F nearer to it than to any other
    jammer, the total field peaks within radius_m of it (the single-jammer bundled-map test, per jammer).

    Also prints each jammer's footprint: the share of free cells its own field lifts above the floor, and the
    share of the cells above the floor where it is the strongest contributor.
    """
    import numpy as np
    d = np.stack([np.hypot(X - j[0], Y - j[1]) for j in jams])
    nearest = np.argmin(d, axis=0)
    own = np.stack([np.where(np.isfinite(c["db"]), c["db"], -np.inf) for c in comps])
    strongest = np.argmax(own, axis=0)
    lit = free & (field_db > args.floor_dbm)
    n_free, n_lit = int(free.sum()), max(int(lit.sum()), 1)
    lines = [f"peak check of the total field (maximum over the cells of F nearest to each jammer; PASS within "
             f"{radius_m:g} m) and footprints (own field above the floor, share of free cells; strongest "
             f"contributor, share of the cells above the floor):"]
    ok, dists = True, []
    for k, (jam, power) in enumerate(zip(jams, powers)):
        region = in_f & (nearest == k)
        vals = np.where(region, field_db, -np.inf)
        idx = int(np.argmax(vals))
        px, py = X.ravel()[idx], Y.ravel()[idx]
        dist = float(np.hypot(px - jam[0], py - jam[1]))
        dists.append(dist)
        ok = ok and dist <= radius_m
        footprint = free & (own[k] > args.floor_dbm)
        lines.append(f"  jammer {k + 1} ({jam[0]:.1f}, {jam[1]:.1f}) {power:g} dBm: peak {vals.ravel()[idx]:.1f} dBm "
                     f"at ({px:.1f}, {py:.1f}), {dist:.1f} m away; own field above floor in "
                     f"{100 * footprint.sum() / n_free:.1f} % of free cells, strongest in "
                     f"{100 * (lit & (strongest == k)).sum() / n_lit:.1f} % of the lit cells; spikes "
                     f"{comps[k]['spikes']}, holes {comps[k]['holes']}")
    gaps = [f"{k + 1}-{m + 1} {np.linalg.norm(jams[k][:2] - jams[m][:2]):.0f} m"
            for k in range(len(jams)) for m in range(k + 1, len(jams))]
    lines.append("  jammer distances: " + ", ".join(gaps))
    lines.append("  verdict: " + ("PASS" if ok else "WARN") + " (every jammer is a peak of the total field)")
    for ln in lines:
        print(ln, flush=True)
    return ok, lines, dists


def free_space_dbm(args, dist, tx_power_dbm):
    import numpy as np
    lam = 299792458.0 / args.frequency_hz
    return tx_power_dbm + 20.0 * np.log10(lam / (4.0 * np.pi * dist))


def validate(args, geom, field_db, free, rx_pts, jam, tx_power_dbm,
             title="free-space check in line-of-sight cells (field - free space, dB):"):
    """Compare one jammer's field with free space in its line-of-sight cells; print the table, return a summary."""
    import numpy as np
    idx = np.flatnonzero(free.ravel() & np.isfinite(field_db.ravel()))
    pts = rx_pts.reshape(-1, 3)[idx]
    los = geom.line_of_sight(jam, pts)
    dist = np.linalg.norm(pts - jam[None, :], axis=1)
    diff = field_db.ravel()[idx] - free_space_dbm(args, dist, tx_power_dbm)
    lines = [title,
             f"  {'distance':>14} {'cells':>7} {'median':>7} {'p10':>7} {'p90':>7}"]
    summary = {}
    for lo, hi in [(0, 50), (50, 100), (100, 200), (200, 1e9), (0, 1e9)]:
        sel = los & (dist >= lo) & (dist < hi)
        label = f"{lo:.0f}-{hi:.0f} m" if hi < 1e8 else (f">= {lo:.0f} m" if lo > 0 else "all")
        if sel.sum() == 0:
            lines.append(f"  {label:>14} {0:>7}")
            continue
        d = diff[sel]
        lines.append(f"  {label:>14} {sel.sum():>7} {np.median(d):7.2f} {np.percentile(d, 10):7.2f} "
                     f"{np.percentile(d, 90):7.2f}")
        summary[label] = (int(sel.sum()), float(np.median(d)), float(np.percentile(d, 10)),
                          float(np.percentile(d, 90)))
    near = summary.get("0-50 m") or summary.get("all")
    ok = near is not None and -2.0 <= near[1] <= 6.0
    lines.append("  verdict: " + ("PASS" if ok else "WARN") +
                 " (median within 50 m in [-2, +6] dB: the incoherent ground and wall reflections add power "
                 "on top of the direct ray; a field well below free space means rays were missed)")
    for ln in lines:
        print(ln, flush=True)
    return summary, ok, lines


def path_check(args, mi, scene, field_db, free, rx_pts, jams, powers, count):
    """Compare the radio map with exact point receivers (PathSolver, power sum of paths) at random free cells.

    Takes `count` cells above the floor (spread over the distance to the nearest jammer) and count // 3 at the
    floor; ~0.1 s per receiver and jammer. With several jammers each is solved alone and the powers are summed in
    mW before the floor, as in the map.
    """
    import numpy as np
    from sionna.rt import PathSolver, Receiver, Transmitter
    rng = np.random.default_rng(args.seed)
    flat = field_db.ravel()
    pts = rx_pts.reshape(-1, 3)
    dist_all = np.min(np.stack([np.linalg.norm(pts - j[None, :], axis=1) for j in jams]), axis=0)
    lit = np.flatnonzero(free.ravel() & (flat > args.floor_dbm))
    dark = np.flatnonzero(free.ravel() & (flat <= args.floor_dbm))
    order = lit[np.argsort(dist_all[lit])]
    pick = list(order[np.linspace(0, len(order) - 1, min(count, len(order))).astype(int)]) if len(order) else []
    if len(dark):
        pick += list(rng.choice(dark, size=min(max(1, count // 3), len(dark)), replace=False))
    for k, idx in enumerate(pick):
        scene.add(Receiver(name=f"ajl_check_{k}", position=mi.Point3f(*(float(c) for c in pts[idx]))))
    mw = np.zeros(len(pick))
    for t, (jam, power) in enumerate(zip(jams, powers)):
        scene.add(Transmitter(name=f"ajl_check_tx_{t}", position=mi.Point3f(*(float(c) for c in jam)),
                              power_dbm=power))
        paths = PathSolver()(scene, max_depth=args.max_depth, los=True, specular_reflection=True,
                             diffuse_reflection=False, refraction=args.refraction,
                             diffraction=not args.no_diffraction, samples_per_src=10 ** 6, seed=args.seed)
        a = np.array(paths.a[0]) + 1j * np.array(paths.a[1])
        pg = np.sum(np.abs(a) ** 2, axis=tuple(range(1, a.ndim)))
        mw += 10.0 ** (power / 10.0) * pg[:len(pick)]
        scene.remove(f"ajl_check_tx_{t}")
    for k in range(len(pick)):
        scene.remove(f"ajl_check_{k}")
    several = len(jams) > 1
    lines = [("point-receiver check of the power sum of all jammers (PathSolver per jammer, summed in mW, vs radio "
              "map; both at the floor where weaker):" if several else
              "point-receiver check (PathSolver power sum vs radio map, both at the floor where weaker):"),
             f"  {'x':>8} {'y':>8} {'dist':>6} {'map':>7} {'paths':>7} {'diff':>6}"
             + ("   (dist: to the nearest jammer)" if several else "")]
    diffs = []
    for k, idx in enumerate(pick):
        with np.errstate(divide="ignore"):
            ps = max(10.0 * np.log10(mw[k]), args.floor_dbm)
        diffs.append(flat[idx] - ps)
        lines.append(f"  {pts[idx][0]:8.1f} {pts[idx][1]:8.1f} {dist_all[idx]:6.0f} {flat[idx]:7.1f} {ps:7.1f} "
                     f"{flat[idx] - ps:+6.1f}")
    d = np.abs(np.array(diffs))
    lines.append(f"  {len(d)} cells: median |diff| {np.median(d):.1f} dB, {int(np.sum(d <= 3))} within 3 dB")
    for ln in lines:
        print(ln, flush=True)
    return lines


# ---------------------------------------------------------------------------------------------------------------
# Output


def write_raster(path, header, xs, ys, values, fmt):
    import numpy as np
    X, Y = np.meshgrid(xs, ys)
    with open(path, "w") as fh:
        fh.write(header + "\n")
        for x, y, v in zip(X.ravel(), Y.ravel(), values.ravel()):
            fh.write(f"{x:.3f},{y:.3f}," + ("nan" if np.isnan(v) else fmt % v) + "\n")


def jammer_yaml(args, jams, powers):
    """`jammer:` for one jammer (the single-jammer layout), `jammers:` for several or none (SCENARIO_FORMAT.md)."""
    if len(jams) == 1:
        jam = jams[0]
        return (f"jammer:\n  position: [{jam[0]:.3f}, {jam[1]:.3f}, {jam[2]:.3f}]\n  tx_power_dbm: {powers[0]}\n"
                f"  frequency_hz: {args.frequency_hz:.6g}\n")
    if not jams:
        return "jammers: []\n"
    return "jammers:\n" + "".join(
        f"  - {{position: [{j[0]:.3f}, {j[1]:.3f}, {j[2]:.3f}], tx_power_dbm: {p}, "
        f"frequency_hz: {args.frequency_hz:.6g}}}\n" for j, p in zip(jams, powers))


def write_yaml(path, args, grid, jams, powers, source):
    nx, ny, res, x0, y0 = grid
    text = f"""format: ajl-scenario/1
name: {args.name}
frame_id: map
grid:
  resolution: {res}
  origin: [{x0}, {y0}]
  size: [{nx}, {ny}]
buildings: buildings.ply
heights: heights.csv
field: field.csv
{jammer_yaml(args, jams, powers)}measurement:
  receiver_height: {args.receiver_height}
  noise_variance: {args.noise_variance}
  floor_dbm: {args.floor_dbm}
source: "{source}"
"""
    with open(path, "w") as fh:
        fh.write(text)


def write_preview(path, args, grid, field_db, obstacle, jams, powers, title_extra):
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    nx, ny, res, x0, y0 = grid
    ext = [x0, x0 + nx * res, y0, y0 + ny * res]
    fig, ax = plt.subplots(figsize=(9, 8))
    vmax = max(np.nanmax(field_db), args.floor_dbm + 1.0)  # a no-jammer field is flat at the floor
    im = ax.imshow(np.where(obstacle, np.nan, field_db), origin="lower", extent=ext, cmap="viridis",
                   vmin=args.floor_dbm, vmax=vmax, interpolation="nearest")
    bld = np.ma.masked_where(~obstacle, np.ones_like(field_db))
    ax.imshow(bld, origin="lower", extent=ext, cmap="Greys", vmin=0, vmax=1.5, interpolation="nearest")
    for k, (jam, power) in enumerate(zip(jams, powers), 1):
        label = "jammer" if len(jams) == 1 else f"jammer {k} ({power:g} dBm)"
        ax.plot(jam[0], jam[1], marker="*", color="red", markersize=16, markeredgecolor="white", linestyle="none",
                label=label)
        if len(jams) > 1:
            ax.annotate(str(k), (jam[0], jam[1]), xytext=(7, 7), textcoords="offset points", color="white",
                        fontweight="bold")
    if jams:
        ax.legend(loc="upper right")
    ax.set_xlabel("x [m] (map frame)")
    ax.set_ylabel("y [m]")
    what = "received jammer power" if len(jams) <= 1 else f"total received power of {len(jams)} jammers"
    ax.set_title(f"{args.name}: {what} at {args.receiver_height} m\n{title_extra}", fontsize=10)
    fig.colorbar(im, ax=ax, label="RSS [dBm] (floor %.0f dBm); grey = buildings" % args.floor_dbm, shrink=0.85)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def write_readme(path, args, argv, lines):
    """README.md with the exact command that made the scenario and the generator's own checks."""
    import shlex
    cmd = "scripts/make_scenario.py " + " ".join(shlex.quote(a) for a in argv)
    with open(path, "w") as fh:
        fh.write(f"# {args.name}\n\nMade with (from the repository root, virtualenv as in docs/FIELDS.md):\n\n"
                 f"    {cmd}\n\nGenerator output:\n\n")
        for ln in lines:
            fh.write("    " + ln + "\n")


# ---------------------------------------------------------------------------------------------------------------


def main(argv):
    args = parse_args(argv)
    if args.setup_venv:
        setup_venv()
        return 0
    import_sionna_or_reexec()
    import numpy as np
    import mitsuba as mi
    mi.set_variant(VARIANT)
    import sionna.rt as rt
    from sionna.rt import PlanarArray, Transmitter, load_scene
    log(f"Sionna RT {rt.__version__}, Mitsuba {mi.__version__}, variant {VARIANT}, "
        f"DRJIT_LIBLLVM_PATH={os.environ.get('DRJIT_LIBLLVM_PATH', '(unset)')}")

    scene_file = getattr(rt.scene, args.scene) if args.scene in BUILTIN_SCENES else os.path.abspath(args.scene)
    if not os.path.exists(scene_file):
        raise SystemExit(f"make_scenario: scene '{args.scene}' is neither a built-in scene nor a file")
    scene = load_scene(scene_file, merge_shapes=True, merge_shapes_exclude_regex=args.ground_regex)
    geom = Geometry(mi, scene, args.ground_regex)
    log(f"scene {args.scene}: ground objects {[n for n, _ in geom.ground_meshes]}, "
        f"{len(geom.building_meshes)} building objects")

    x0, y0, x1, y1 = args.area
    res = args.resolution
    nx, ny = int(round((x1 - x0) / res)), int(round((y1 - y0) / res))
    grid = (nx, ny, res, x0, y0)
    xs = x0 + (np.arange(nx) + 0.5) * res
    ys = y0 + (np.arange(ny) + 0.5) * res
    X, Y = np.meshgrid(xs, ys)

    # Heights above local ground at cell centres (SCENARIO_FORMAT.md: obstacle when > 0.5 m).
    gz = geom.ground_z(X, Y)
    if np.isnan(gz).any():
        frac = np.isnan(gz).mean()
        log(f"warning: {100 * frac:.1f} % of the cells have no ground below them; using z = 0 there")
        gz = np.where(np.isnan(gz), 0.0, gz)
    top = geom.cast_down(geom.buildings, X, Y)
    heights = np.where(np.isnan(top), 0.0, np.maximum(top - gz, 0.0))
    obstacle = heights > args.obstacle_height
    free = ~obstacle
    ground_range = float(gz.max() - gz.min())
    log(f"grid {nx} x {ny} cells at {res} m; obstacles {100 * obstacle.mean():.1f} %; "
        f"ground z range {ground_range:.2f} m")

    # Jammers: each must sit in a free cell of F, at its height above the local ground.
    # F is the largest connected free region (SCENARIO_FORMAT.md); a jammer in an enclosed courtyard could never
    # be approached, and the field's maximum over F would lie far from it.
    from scipy import ndimage
    labels, n_comp = ndimage.label(free, structure=np.ones((3, 3), dtype=int))
    largest = 1 + int(np.argmax(np.bincount(labels.ravel())[1:])) if n_comp > 0 else 0
    in_f = free & (labels == largest)
    several = len(args.jammers) > 1
    jams, powers = [], []
    for k, (jx, jy, jh, power) in enumerate(args.jammers, 1):
        flag = f"--jammer #{k}" if several else "--jammer"
        jc = (int((jx - x0) // res), int((jy - y0) // res))
        if not (0 <= jc[0] < nx and 0 <= jc[1] < ny):
            raise SystemExit(f"make_scenario: {flag} lies outside --area")
        if obstacle[jc[1], jc[0]]:
            raise SystemExit(f"make_scenario: {flag} {[jx, jy]} is inside a building "
                             f"(height {heights[jc[1], jc[0]]:.1f} m)")
        if not in_f[jc[1], jc[0]] and not args.allow_enclosed_jammer:
            raise SystemExit(f"make_scenario: {flag} {[jx, jy]} is in an enclosed free region (courtyard), not "
                             f"in the largest connected free region F; move it or pass --allow-enclosed-jammer")
        jgz = float(geom.ground_z(np.array([jx]), np.array([jy]))[0])
        jgz = 0.0 if np.isnan(jgz) else jgz
        jams.append(np.array([jx, jy, jgz + jh]))
        powers.append(power)
    for a in range(len(jams)):
        for b in range(a + 1, len(jams)):
            gap = float(np.linalg.norm(jams[a][:2] - jams[b][:2]))
            if gap < res:
                raise SystemExit(f"make_scenario: --jammer #{a + 1} and #{b + 1} are {gap:.2f} m apart, less than one "
                                 f"cell ({res} m): give one jammer with the summed power instead")

    rx_pts = np.stack([X, Y, gz + args.receiver_height], axis=-1)
    use_mesh = args.surface == "mesh" or (args.surface == "auto" and ground_range > args.flat_tolerance)
    surface, rx_plane_z = None, None
    if not jams:
        log("no jammer: no ray tracing, every free cell at the floor")
    elif use_mesh:
        xe = x0 + np.arange(nx + 1) * res
        ye = y0 + np.arange(ny + 1) * res
        XE, YE = np.meshgrid(xe, ye)
        ze = geom.ground_z(XE, YE)
        ze = np.where(np.isnan(ze), np.nanmedian(ze) if np.isfinite(ze).any() else 0.0, ze)
        surface = terrain_surface(mi, xe, ye, ze + args.receiver_height)
        log("measurement surface: mesh following the ground at receiver height")
    else:
        rx_plane_z = float(np.median(gz)) + args.receiver_height
        log(f"measurement surface: plane z = {rx_plane_z:.2f} m")

    scene.frequency = args.frequency_hz
    scene.tx_array = PlanarArray(num_rows=1, num_cols=1, pattern="iso", polarization="V")
    scene.rx_array = PlanarArray(num_rows=1, num_cols=1, pattern="iso", polarization="V")

    # Each jammer is traced alone (same seeds as a single-jammer run, so a component equals that run's field) and
    # filtered on its own: a spike or hole is an artefact of one jammer's Monte-Carlo estimate. Jammers are
    # incoherent, so the components add in mW; the floor comes last, on the total.
    t_rt = time.time()
    comps = []
    for k, (jam, power) in enumerate(zip(jams, powers), 1):
        scene.add(Transmitter(name="jammer", position=mi.Point3f(*(float(c) for c in jam)), power_dbm=power))
        log((f"jammer {k}/{len(jams)} at ({jam[0]:.1f}, {jam[1]:.1f}, {jam[2]:.1f}), {power:g} dBm: " if several
             else "") + f"ray tracing: {args.samples:.2e} rays, depth {args.max_depth}, diffraction "
            f"{'off' if args.no_diffraction else 'on'}, refraction {'on' if args.refraction else 'off'}, "
            f"seed {args.seed}")
        pg = trace(args, mi, scene, grid, surface, rx_plane_z)
        scene.remove("jammer")
        comps.append(jammer_field_db(args, pg, power, free))
    t_rt = time.time() - t_rt
    if jams:
        log(f"ray tracing done in {t_rt:.1f} s")

    db = power_sum_db([c["db"] for c in comps], free.shape)
    unreached = free & np.logical_and.reduce([c["unreached"] for c in comps] + [np.ones_like(free)])
    n_spikes = sum(c["spikes"] for c in comps)
    n_holes = sum(c["holes"] for c in comps)
    below = free & np.isfinite(db) & (db < args.floor_dbm)
    field = at_floor_where_weaker(args, db, free)
    at_floor = free & (field <= args.floor_dbm)
    n_free = int(free.sum())
    stats = (f"free cells {n_free}; unreached {100 * unreached.sum() / n_free:.1f} %, below floor "
             f"{100 * below.sum() / n_free:.1f} %, at floor {100 * at_floor.sum() / n_free:.1f} %; "
             f"spikes removed {n_spikes}, holes filled {n_holes}")
    log(stats)

    check_lines, ok, near = [], True, []
    if not jams:
        check_lines = [f"no jammer: no ray tracing, all {n_free} free cells at the floor ({args.floor_dbm} dBm)"]
    elif not several:
        summary, ok, check_lines = validate(args, geom, field, free, rx_pts, jams[0], powers[0])
        near = [summary.get("0-50 m")]
    else:
        for k, (jam, power, c) in enumerate(zip(jams, powers, comps), 1):
            summary, ok_k, lines = validate(
                args, geom, at_floor_where_weaker(args, c["db"], free), free, rx_pts, jam, power,
                title=f"free-space check, jammer {k} at ({jam[0]:.1f}, {jam[1]:.1f}), {power:g} dBm: its own field "
                      f"in its line-of-sight cells (field - free space, dB):")
            ok, check_lines = ok and ok_k, check_lines + lines
            near.append(summary.get("0-50 m"))
        peaks_ok, lines, peak_dists = peak_check(args, X, Y, field, free, in_f, jams, powers, comps)
        check_lines += lines
    if args.path_check > 0:
        t_pc = time.time()
        check_lines += path_check(args, mi, scene, field, free, rx_pts, jams, powers, args.path_check)
        log(f"point-receiver check took {time.time() - t_pc:.1f} s")
    if len(jams) == 1:
        kmax = np.nanargmax(field)
        amax = np.array([X.ravel()[kmax], Y.ravel()[kmax]])
        argmax_dist = float(np.linalg.norm(amax - jams[0][:2]))
        log(f"field max {np.nanmax(field):.1f} dBm at ({amax[0]:.1f}, {amax[1]:.1f}), {argmax_dist:.1f} m from the "
            f"jammer")

    os.makedirs(args.out, exist_ok=True)
    verts, faces = crop_building_mesh(geom, x0, y0, x1, y1)
    write_ply(os.path.join(args.out, "buildings.ply"), verts, faces)
    write_raster(os.path.join(args.out, "heights.csv"), "x,y,height_m", xs, ys, np.round(heights, 2), "%.2f")
    write_raster(os.path.join(args.out, "field.csv"), "x,y,rss_dbm", xs, ys, field, "%.2f")
    scene_label = args.scene if args.scene in BUILTIN_SCENES else os.path.basename(args.scene)
    jammer_heights = [j[2] for j in args.jammers]
    heights_m = "/".join(f"{h:g}" for h in (jammer_heights if len(set(jammer_heights)) > 1 else jammer_heights[:1]))
    if not jams:
        source = (f"no jammer: every free cell at the floor, no ray tracing; geometry from Sionna RT "
                  f"{rt.__version__}, scene {scene_label}; made by scripts/make_scenario.py --no-jammer")
    else:
        who = (f"jammer {args.jammers[0][2]} m above ground" if not several else
               f"{len(jams)} jammers {heights_m} m above ground ({'/'.join(f'{p:g}' for p in powers)} dBm), each "
               f"traced alone and summed in linear power (mW) before the floor")
        source = (f"Sionna RT {rt.__version__} RadioMapSolver ({VARIANT}), scene {scene_label}, "
                  f"{args.samples:.1e} rays{' per jammer' if several else ''}, depth {args.max_depth}, reflection "
                  f"on, diffraction {'off' if args.no_diffraction else 'on'}, refraction "
                  f"{'on' if args.refraction else 'off'}, seed {args.seed}, {who}, "
                  f"{'ground-following mesh' if use_mesh else 'planar'} surface; spikes > {args.spike_db} dB "
                  f"filtered ({n_spikes}), {n_holes} Monte-Carlo holes filled, unreached and weaker cells at the "
                  f"floor; made by scripts/make_scenario.py")
    source += f"; {args.source}" if args.source else ""
    write_yaml(os.path.join(args.out, "scenario.yaml"), args, grid, jams, powers, source.replace('"', "'"))
    share = f"at floor {100 * at_floor.sum() / n_free:.0f} % of free cells"
    if not jams:
        title = f"no jammer: every free cell at the floor ({args.floor_dbm:g} dBm)"
    elif not several:
        title = (f"{args.samples:.0e} rays, depth {args.max_depth}; {share}; LoS 0-50 m vs free space: median "
                 f"{near[0][1]:+.1f} dB" if near[0] else "")
    else:
        title = (f"{args.samples:.0e} rays per jammer, depth {args.max_depth}; {share}\nLoS 0-50 m vs free "
                 f"space per jammer: medians " + " / ".join(f"{n[1]:+.1f}" if n else "-" for n in near) + " dB")
    write_preview(os.path.join(args.out, "preview.png"), args, grid, field, obstacle, jams, powers, title)
    log(f"wrote {args.out}: {len(verts)} vertices / {len(faces)} faces in buildings.ply")
    head = f"summary: scenario {args.name}, {nx}x{ny} cells"
    if not jams:
        summary_line = f"{head}, no jammer, total {time.time() - T0:.1f} s, {stats}"
    elif not several:
        summary_line = (f"{head}, ray tracing {t_rt:.1f} s, total {time.time() - T0:.1f} s, {stats}, argmax "
                        f"{argmax_dist:.1f} m from jammer, free-space check {'PASS' if ok else 'WARN'}")
    else:
        summary_line = (f"{head}, {len(jams)} jammers, ray tracing {t_rt:.1f} s, total {time.time() - T0:.1f} s, "
                        f"{stats}, peaks " + "/".join(f"{d:.1f}" for d in peak_dists) + " m from their jammers, "
                        f"free-space check {'PASS' if ok else 'WARN'}, peak check {'PASS' if peaks_ok else 'WARN'}")
    write_readme(os.path.join(args.out, "README.md"), args, argv, check_lines + [summary_line])
    print(summary_line, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
