#!/usr/bin/env python3
"""Writes the seed corpus fuzz/corpus/<target>/seed-* (the byte layout is decode.hpp's).

Deterministic: rerunning rewrites the same files. Regression inputs (regression-*) are left alone.
Usage: fuzz/make_seeds.py [CORPUS_DIR]   (default: the corpus/ directory next to this script)
"""
import os
import random
import struct
import sys

TARGETS = {  # name: (dimension, number of points)
    "fuzz_orient2d": (2, 3),
    "fuzz_incircle": (2, 4),
    "fuzz_orient3d": (3, 4),
    "fuzz_insphere": (3, 5),
    "fuzz_kernel": (2, 4),  # four planar points; the first trailing byte picks the operation
}
RAW, GRID, WIDE, NUDGE, DUPLICATE = range(5)
POISON = 0x08


def raw(points):
    return bytes([RAW]) + b"".join(struct.pack("<d", x) for p in points for x in p)


def grid(ints, width_code=3, scale=134, offset=0, bits=8):
    """ints: integer coordinates, stored in `bits` bits; width_code 0..3 decodes 2, 3, 4, 8 bits."""
    mask = (1 << bits) - 1
    return bytes([GRID, width_code, scale, offset]) + bytes((v & mask) for p in ints for v in p)


def wide(coords, base, spread):
    """coords: (exponent byte, 16-bit word: bit 15 sign, bit 14 special, low 14 bits mantissa)."""
    out = bytes([WIDE, base, spread])
    for e, m in coords:
        out += bytes([e]) + struct.pack("<H", m)
    return out


def checks(rng):
    """The trailing bytes check.hpp reads: permutation, axes, power-of-two scale."""
    return bytes([rng.randrange(256), rng.randrange(256), rng.randrange(256)])


def seeds(dim, n, rng):
    out = {}
    rnd = lambda k: bytes(rng.randrange(256) for _ in range(k))

    def add(name, data):  # data, then the bytes the checks read
        out[name] = data + checks(rng)

    # raw: simple, degenerate and extreme doubles.
    simplex = [[0.0] * dim] + [[1.0 if j == i else 0.0 for j in range(dim)] for i in range(dim)]
    extra = [[0.25 + 0.125 * j for j in range(dim)], [0.5] * dim]
    pts = (simplex + extra)[:n]
    add("raw-unit-simplex", raw(pts))
    add("raw-collinear-large", raw([[1e300 * (i + 1)] * dim for i in range(n)]))
    add("raw-subnormal", raw([[5e-324 * (i + 1 + j) for j in range(dim)] for i in range(n)]))
    dbl_max = 1.7976931348623157e308
    add("raw-near-dbl-max",
        raw([[(-1) ** (i + j) * dbl_max / (1 + (i == j)) for j in range(dim)] for i in range(n)]))
    add("raw-tiny-and-huge", raw([[1e-300 if (i + j) % 2 else 1e300 for j in range(dim)] for i in range(n)]))
    add("raw-offset-1e15", raw([[1e15 + rng.randrange(-4, 5) * 0.125 for _ in range(dim)] for _ in range(n)]))
    nan_pts = [list(p) for p in pts]
    nan_pts[n - 1][0] = float("nan")
    add("raw-nan", raw(nan_pts))
    inf_pts = [list(p) for p in pts]
    inf_pts[0][dim - 1] = float("-inf")
    add("raw-minus-inf", raw(inf_pts))
    for k in range(3):
        add(f"raw-random-{k}", bytes([RAW]) + rnd(8 * dim * n))

    # grid: exact degeneracies at several scales and offsets.
    on_line = [[i * (j + 1) for j in range(dim)] for i in range(n)]  # all on one line
    square = [[0, 0], [4, 0], [4, 4], [0, 4], [2, 2]]  # incircle: cocircular first four
    cube = [[0, 0, 0], [2, 0, 0], [0, 2, 0], [0, 0, 2], [2, 2, 0]]  # insphere: cospherical
    pythagorean = [[5, 0], [3, 4], [-4, 3], [0, -5]]
    add("grid-collinear", grid(on_line))
    add("grid-collinear-subnormal", grid(on_line, scale=0))
    add("grid-collinear-huge", grid(on_line, scale=255))
    add("grid-collinear-offset-2p52", grid(on_line, offset=0x80 | 52))
    if dim == 2:
        add("grid-cocircular-square", grid(square[:n]))
        add("grid-cocircular-pythagorean", grid(pythagorean[:n], scale=40))
        add("grid-cocircular-offset-2p40", grid(pythagorean[:n], offset=0x80 | 0x40 | 40))
    else:
        add("grid-cospherical-cube", grid(cube[:n]))
        add("grid-cospherical-cube-subnormal", grid(cube[:n], scale=0))
        coplanar = [[i % 3, i // 3, 0] for i in range(n)]
        add("grid-coplanar-offset-2p45", grid(coplanar, offset=0x80 | 45))
    for width in range(4):
        header = bytes([GRID, width, rng.randrange(256), rng.randrange(256)])
        add(f"grid-random-width{width}", header + rnd(dim * n))

    # wide: one exponent regime per file, and mixtures.
    m = lambda: rng.randrange(1, 1 << 14) | (0x8000 if rng.randrange(2) else 0)
    add("wide-all-subnormal", wide([(128, m()) for _ in range(dim * n)], 0, 0))
    smallest = [(128, 1 | (0x8000 if i % 3 == 0 else 0)) for i in range(dim * n)]
    add("wide-smallest-subnormal", wide(smallest, 0, 0))
    add("wide-near-dbl-max", wide([(128, m() | 0x3f00) for _ in range(dim * n)], 255, 0))
    add("wide-mixed-tiny-huge", wide([(255 if i % 2 else 0, m()) for i in range(dim * n)], 128, 255))
    add("wide-moderate-spread", wide([(rng.randrange(256), m()) for _ in range(dim * n)], 128, 8))
    special = lambda: 0x4000 | rng.randrange(10) | (0x8000 if rng.randrange(2) else 0)
    add("wide-specials", wide([(0, special()) for _ in range(dim * n)], 0, 0))
    add("wide-random", bytes([WIDE]) + rnd(2 + 3 * dim * n))

    # nudge: degenerate sets built in double, then a few ulps off.
    per_point = 2 if dim == 2 else 3  # round: parameter bytes + mirror byte
    flat = (n - 1) * dim + (n - 2)
    shape_bytes = n * per_point if n == dim + 2 else flat
    # (name, centre exponent byte, radius byte, precision byte, nudge kind: 0x80 ulps, 0xc0 grid steps)
    for name, ce, rb, precision, kind in [
            ("moderate", 131, 0x80 | 8, 0, 0x80), ("offset-large-radius-small", 200, 0x80 | 60, 0, 0x80),
            ("subnormal", 2, 0x80 | 0, 0, 0x80), ("huge", 253, 0x80 | 4, 0, 0x80),
            ("independent", 60, 0x40, 0, 0x80), ("10-bits", 131, 0x80 | 8, 0x80 | 9, 0xc0),
            ("26-bits", 100, 0x80 | 20, 0x80 | 25, 0xc0), ("40-bits-ulps", 160, 0x80 | 8, 0x80 | 39, 0x80),
            ("52-bits", 131, 0x80 | 30, 0x80 | 51, 0xc0)]:
        centre = rnd(2 * dim)
        nudges = bytes(rng.choice([0, kind | rng.randrange(8)]) for _ in range(dim * n))
        add(f"nudge-{name}", bytes([NUDGE, ce, rb, precision]) + centre + rnd(shape_bytes) + nudges)
    add("nudge-unnudged", bytes([NUDGE, 131, 0x80 | 8, 0]) + rnd(2 * dim) + rnd(shape_bytes) + bytes(dim * n))
    add("nudge-20-bits-unnudged",
        bytes([NUDGE, 131, 0x80 | 8, 0x80 | 19]) + rnd(2 * dim) + rnd(shape_bytes) + bytes(dim * n))

    # duplicate: each base mode, with point and coordinate copies.
    for base in range(4):
        header = bytes([DUPLICATE, rng.randrange(1, 256), rng.randrange(256), 0, 0, base])
        add(f"duplicate-base{base}", header + rnd(8 * dim * n))
    add("duplicate-shared-coordinates", bytes([DUPLICATE, 0, 0, 0x55, 0x55, GRID]) + rnd(3 + dim * n))

    # poison: a NaN or Inf after each mode's decoding.
    for mode in range(5):
        body = {RAW: raw(pts)[1:], GRID: grid(on_line)[1:]}.get(mode, rnd(40))
        out[f"poison-mode{mode}"] = bytes([mode | POISON]) + body + bytes([rng.randrange(256)])
    return out


# fuzz_refine (its own layout, see the header comment of fuzz_refine.cpp): a 13-byte header, then
# the mode's payload.
R_GRID, R_COLLINEAR, R_CROSSINGS, R_DUPLICATE, R_EXTREME, R_FAN, R_STAR, R_COMB, R_TOUCHING, R_POLYGON = range(10)
NO_HULL, HOLE_SEED, HOLE_SQUARE, FRAME, REGION = 0x01, 0x02, 0x04, 0x08, 0x10  # domain byte
ANGLE = {30: 0, 20: 1, 25: 2, 33: 3, 34: 4, 0: 5}  # quality byte, bits 0-2
OFF_CENTERS, NO_SPLITS, MAX_AREA = 0x08, 0x10, 0x20


def refine_header(mode, count=0, second=0, scale=0, offset=0, domain=0, angle=30, quality=0, areas=0,
                  budget=400, seed_a=0, seed_b=1, size=0):
    """budget: max_steiner (at most 2000); offset: None or k for 2^k; scale: the exponent (s8)."""
    return bytes([mode, count, second, scale & 0xff, 0 if offset is None or offset == 0 else 0x80 | offset,
                  domain, ANGLE[angle] | quality, areas]) + struct.pack("<H", 2000 - budget) + bytes([seed_a, seed_b, size])


def refine_seeds(rng):
    rnd = lambda k: bytes(rng.randrange(256) for _ in range(k))
    s8 = lambda v: v & 0xff
    out = {}
    # The generators of fuzz_cdt, with a frame or the convex hull as the domain.
    out["grid-frame"] = refine_header(R_GRID, 10, 6, domain=NO_HULL | FRAME) + rnd(20 + 12)
    out["collinear-hull-20"] = refine_header(R_COLLINEAR, 12, 5, angle=20) + rnd(60)
    out["crossings-hull-25-off-centers"] = refine_header(R_CROSSINGS, 8, 6, angle=25, quality=OFF_CENTERS) + rnd(32 + 12)
    out["duplicate-frame-33"] = refine_header(R_DUPLICATE, 12, 8, domain=NO_HULL | FRAME, angle=33) + rnd(50)
    out["extreme-subnormal"] = refine_header(R_EXTREME, 6, 4) + struct.pack("<H", 0) + rnd(12 + 8)
    out["extreme-2p400-34"] = refine_header(R_EXTREME, 6, 4, angle=34) + struct.pack("<H", 1470) + rnd(12 + 8)
    # Small input angles.
    fan = lambda steps: b"".join(bytes([0x40, e, 0x20]) for e in steps)
    out["fan-tiny-angles"] = (refine_header(R_FAN, 3, budget=300) + bytes([s8(-2), 3]) + struct.pack("<H", 5000) +
                              bytes([0x01, 0x20]) + fan([20, 3]))
    out["fan-wedge-1-degree-off-centers"] = (refine_header(R_FAN, 0, quality=OFF_CENTERS, budget=300) + bytes([0, 0]) +
                                             struct.pack("<H", 0) + bytes([0x01, 0x10]) + fan([6]))
    out["star-thin-spikes"] = (refine_header(R_STAR, 2, domain=NO_HULL, budget=500) + bytes([0, 0]) + struct.pack("<H", 1234) +
                               b"".join(bytes([rng.randrange(64), 0, 10]) for _ in range(5)))
    out["star-square-hole-25"] = (refine_header(R_STAR, 4, domain=NO_HULL | HOLE_SQUARE, angle=25, seed_a=0, seed_b=0, size=4) +
                                  bytes([0, 0]) + struct.pack("<H", 0) + b"".join(bytes([0, 0, 3]) for _ in range(7)))
    out["comb"] = refine_header(R_COMB, 6, domain=NO_HULL, budget=600) + bytes([6, 5, 3]) + bytes(2 * 7)
    out["comb-tilted-no-splits"] = (refine_header(R_COMB, 4, domain=NO_HULL, quality=NO_SPLITS, budget=600) + bytes([4, 8, 2]) +
                                    b"".join(bytes([rng.randrange(256), s8(rng.randrange(-20, 20))]) for _ in range(5)))
    # Near-touching features.
    out["touching-vertex-near-segment"] = (refine_header(R_TOUCHING, 1, domain=NO_HULL, budget=500) +
                                           bytes([0x10, s8(-5), s8(-3), 7, 5, 128, 1, s8(-1), s8(-6), 4]) +
                                           bytes([0x10, 2, 0, s8(-4), 6, 85, 0, 2, 0, 0]))
    out["touching-parallel-segments"] = (refine_header(R_TOUCHING, 0, domain=NO_HULL, budget=500) +
                                         bytes([1, s8(-6), s8(-2), 6, 3, 1, 1, 0, 2]))
    out["touching-near-duplicate-20"] = (refine_header(R_TOUCHING, 0, angle=20, budget=400) +
                                         bytes([2, 0, 0, 5, 1, 2, s8(-3), s8(-4), 4]))
    # Polygons: a region with an area bound, a global bound without an angle bound, far off the origin.
    out["polygon-region-area"] = (refine_header(R_POLYGON, 9, 2, domain=NO_HULL | REGION, quality=MAX_AREA, areas=0x32,
                                                budget=400) + rnd(12 + 12 + 4))
    out["polygon-area-only"] = refine_header(R_POLYGON, 5, 0, domain=NO_HULL, angle=0, quality=MAX_AREA, areas=4) + rnd(16)
    out["polygon-offset-2p40-hole-seed"] = (refine_header(R_POLYGON, 7, 1, scale=-10, offset=40, domain=HOLE_SEED, seed_a=3,
                                                          seed_b=7, budget=400) + rnd(20 + 2))
    out["polygon-no-budget"] = refine_header(R_POLYGON, 6, 0, domain=NO_HULL, budget=0) + rnd(14)
    return out


# fuzz_surface (its own layout, see the header comment of fuzz_surface.cpp): an options byte (range
# factor, ulp nudges), a size byte (2^-(b % 41)), then the bytes the surface generator reads.
def surface_seeds(rng):
    rnd = lambda k: bytes(rng.randrange(256) for _ in range(k))
    out = {}
    for size in (0, 3, 10, 20, 40):  # 1, 1/8, about 1e-3, 1e-6, 1e-12
        out[f"size-2p-{size}"] = bytes([0, size]) + rnd(200)
    out["range-quarter"] = bytes([4, 2]) + rnd(200)
    out["range-16-size-half"] = bytes([7, 1]) + rnd(200)
    out["nudged-size-2p-12"] = bytes([0x08, 12]) + rnd(240)
    out["zeros"] = bytes([0, 10])  # every generator byte zero
    return out


def write_seeds(corpus, target, data_by_name):
    d = os.path.join(corpus, target)
    os.makedirs(d, exist_ok=True)
    for name in os.listdir(d):
        if name.startswith("seed-"):
            os.remove(os.path.join(d, name))
    for name, data in data_by_name.items():
        with open(os.path.join(d, "seed-" + name), "wb") as f:
            f.write(data)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    corpus = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "corpus")
    for target, (dim, n) in TARGETS.items():
        write_seeds(corpus, target, seeds(dim, n, random.Random(target)))
    write_seeds(corpus, "fuzz_refine", refine_seeds(random.Random("fuzz_refine")))
    write_seeds(corpus, "fuzz_surface", surface_seeds(random.Random("fuzz_surface")))


if __name__ == "__main__":
    main()
