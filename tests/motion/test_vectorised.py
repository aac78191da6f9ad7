"""The batched geometry of the simulation against the per-polygon / pairwise ways it
replaced, on real input (a seeded lane world with hundreds of obstacles and its
plan) and on the edge cases: points inside, on an edge, on a vertex, touching."""
import numpy as np
import pytest

import rimmp_fm
from rimmp_fm.bench.families import lane_world
from rimmp_fm.geometry import grow
from rimmp_fm.motion import DWA, Limits, State, Supervisor
from rimmp_fm.motion import shapes
from rimmp_fm.motion.shapes import Polygon, Tunnel
from rimmp_fm.motion.statics import Statics
from rimmp_fm.motion.world import World

R = "0.25"      # the lane world robot's radius (exact, as grow() wants)
RF = 0.25


@pytest.fixture(scope="module")
def lane():
    spec = rimmp_fm.load_spec(lane_world(300, seed=3).text)
    plan = rimmp_fm.plan(spec, timeout=120)
    assert plan.status == "sat"
    return spec, plan, World.of(spec, R)


def _points(world: World, rng, n=3000):
    """Random points, plus every obstacle's vertices, edge midpoints and centres,
    and points exactly R outside an edge of each box (touching at distance R)."""
    lo, hi = world.workspace.vertices.min(axis=0), world.workspace.vertices.max(axis=0)
    pts = [rng.uniform(lo, hi, (n, 2))]
    for o in world.obstacles:
        V = o.vertices
        W = np.roll(V, -1, axis=0)
        pts += [V, (V + W) / 2, V.mean(axis=0, keepdims=True)]
        if len(V) == 4:    # a box: straight out of the bottom edge's midpoint by R
            pts.append(((V[0] + V[1]) / 2 - (0.0, RF))[None])
    return np.concatenate(pts)


def test_clearance_per_obstacle_is_the_per_polygon_minimum(lane):
    _, _, world = lane
    P = _points(world, np.random.default_rng(0))
    got = world.statics.clearance(P)
    want = np.array([o.signed_distance(P).min() for o in world.obstacles])
    assert np.array_equal(got, want) and (want < 0).all()      # each contains its centre
    on = np.concatenate([o.vertices for o in world.obstacles])  # on vertices only
    want = np.array([o.signed_distance(on).min() for o in world.obstacles])
    assert np.array_equal(world.statics.clearance(on), want) and (want == 0).any()
    far = np.random.default_rng(5).uniform(-40, -10, (50, 2))  # outside the workspace
    want = np.array([o.signed_distance(far).min() for o in world.obstacles])
    assert np.array_equal(world.statics.clearance(far), want) and (want > 10).all()


def test_clearance_along_a_trajectory_is_the_per_polygon_minimum(lane):
    _, plan, world = lane
    wps = np.array([[float(c) for c in p] for p in plan.waypoints])
    t = np.linspace(0, 1, 400)[:, None]
    P = np.concatenate([a + t * (b - a) for a, b in zip(wps, wps[1:])])
    got = world.statics.clearance(P)
    want = np.array([o.signed_distance(P).min() for o in world.obstacles])
    assert np.array_equal(got, want)


def test_clear_agrees_with_every_polygon_checked_in_turn(lane):
    _, _, world = lane
    rng = np.random.default_rng(1)
    P = _points(world, rng, 500)
    for r in (0.0, RF, 0.3):
        for k in range(0, len(P), 17):
            batch = P[k:k + 1] if k % 2 else P[k:k + 5]
            want = all(np.all(o.signed_distance(batch) > r) for o in world.obstacles)
            assert world.statics.clear(batch, r) == want, (batch, r)


def test_touching_at_exactly_r_is_not_clear():
    box = Polygon.of("b", [(0, 0), (2, 0), (2, 1), (0, 1)])
    tri = Polygon.of("t", [(5, 5), (7, 5), (5, 6)])
    st = Statics([box, tri])
    assert not st.clear([(1.0, -0.25)], 0.25)            # distance exactly 0.25
    assert st.clear([(1.0, -0.2500001)], 0.25)
    assert not st.clear([(2.0, 1.0)], 0.0)               # on a vertex
    assert not st.clear([(5.5, 5.2)], 0.0)               # inside
    assert st.clearance([(1.0, 0.5)])[0] == box.signed_distance((1.0, 0.5)) == -0.5
    assert st.clearance([(5.0, 5.0), (9.0, 9.0)])[1] == 0.0


def _old_vertices(t: Tunnel) -> np.ndarray:
    """The pairwise vertex enumeration the plots used before (quadratic in the rows)."""
    n, pts = len(t.b), []
    for i in range(n):
        for j in range(i + 1, n):
            M = np.array([t.A[i], t.A[j]])
            if abs(np.linalg.det(M)) < 1e-12:
                continue
            p = np.linalg.solve(M, np.array([t.b[i], t.b[j]]))
            if np.all(t.values(p) <= 1e-9):
                pts.append(p)
    return np.unique(np.round(np.array(pts), 6), axis=0) if pts else np.zeros((0, 2))


def _same_points(a, b):
    a = np.unique(np.round(a, 6), axis=0)
    return a.shape == b.shape and np.allclose(a, b, atol=1e-6)


def test_tunnel_vertices_by_clipping_match_the_pairwise_enumeration(lane):
    _, plan, _ = lane
    for rows in plan.to_json()["tunnels"]:
        t = Tunnel.from_rows(rows)
        core = t.core(1e-6)
        assert 3 <= len(core) < len(t.b)
        # the pairwise way on the core rows (all rows would take minutes)
        assert _same_points(t.vertices(), _old_vertices(Tunnel(t.A[core], t.b[core])))
    rng = np.random.default_rng(2)
    for _ in range(40):      # random polytopes around the origin, some with redundant rows
        ang = np.sort(rng.uniform(0, 2 * np.pi, int(rng.integers(3, 12))))
        A = np.stack([np.cos(ang), np.sin(ang)], 1)
        b = rng.uniform(0.5, 3.0, len(ang))
        t = Tunnel(A, b)
        assert _same_points(t.vertices(), _old_vertices(t))


def test_tunnel_violation_with_the_core_is_the_full_maximum(lane):
    _, plan, world = lane
    P = _points(world, np.random.default_rng(3), 2000)
    for rows in plan.to_json()["tunnels"]:
        t = Tunnel.from_rows(rows)
        V = t.vertices()
        Q = np.concatenate([P, V, (V + np.roll(V, -1, axis=0)) / 2])   # vertices, on edges
        full = np.maximum((Q @ t.A.T - t.b).max(axis=1), 0.0)
        assert np.array_equal(t.violation(Q), full)
        assert (full == 0).sum() > len(V)


def test_dwa_with_the_core_rows_proposes_what_it_did_with_every_row(lane, monkeypatch):
    spec, plan, _ = lane
    lim = Limits.of(spec.robot("R1"))
    sup = Supervisor(lim.A, lim.B, lim.eps, 0.5, lim.radius)
    dwa = DWA(lim, lim.eps, sup)
    rng = np.random.default_rng(4)
    centers, radii = np.array([[30.0, 2.0]]), np.array([0.3])
    tunnels = [Tunnel.from_rows(r) for r in plan.to_json()["tunnels"]]
    cases = []
    for t, a, b in zip(tunnels, plan.waypoints, plan.waypoints[1:]):
        a, b = np.array([float(c) for c in a]), np.array([float(c) for c in b])
        V = t.vertices()
        for _ in range(60):
            w = rng.dirichlet(np.ones(len(V)))
            p = w @ V if rng.random() < 0.7 else V[int(rng.integers(len(V)))]  # inside / vertex
            s = State(float(p[0]), float(p[1]), float(rng.uniform(-np.pi, np.pi)),
                      float(rng.uniform(0, lim.vmax)))
            cases.append((s, b, t))
    got = [dwa.propose(s, tg, t, 0.0, 0.1, centers, radii) for s, tg, t in cases]
    monkeypatch.setattr(Tunnel, "core", lambda self, slack: None)
    want = [dwa.propose(s, tg, t, 0.0, 0.1, centers, radii) for s, tg, t in cases]
    assert got == want
    assert sum(p.admissible for p in got) > 0 and any(p.admissible < 170 for p in got)


def test_grown_vertices_are_the_exact_c_obstacles_in_floats(lane):
    spec, _, world = lane
    for o, g in zip(spec.obstacles, world.grown):
        exact = np.array([(float(x), float(y)) for x, y in grow(o.polygon, R).vertices()])
        assert _same_points(g.vertices, np.unique(np.round(exact, 6), axis=0)), o.name
    acute = Polygon.of("a", [(0, 0), (10, 0), (0, 0.2)])   # a sharp corner moves far out
    A = np.array([[0.0, -1.0], [0.02, 1.0], [-1.0, 0.0]])
    b = A @ np.array([0.0, 0.0]) + RF * np.hypot(A[:, 0], A[:, 1])
    b[1] = 0.2 + RF * np.hypot(0.02, 1.0)
    from rimmp_fm.motion.world import _bounded_clip
    P = _bounded_clip(A, b, acute.vertices)
    assert np.all(P @ A.T - b <= 1e-9) and P[:, 0].max() > 20


def test_clip_of_an_empty_or_unbounded_set():
    assert len(shapes.clip([[1, 0], [-1, 0]], [0, -1])) == 0               # x <= 0 and x >= 1
    assert Tunnel(np.array([[1.0, 0.0]]), np.array([1.0])).core(1e-6) is None  # a half-plane


def test_tunnel_rows_parse_as_they_did_through_fractions(lane):
    from fractions import Fraction
    _, plan, _ = lane
    rows = [r for t in plan.to_json()["tunnels"] for r in t]
    rows += [["-87/4", "3", "0.1"], [Fraction(1, 3), 2, "1e-3"], ["0", "0", "5"]]
    old_A, old_b = [], []
    for row in rows:
        h0, h1, c = (float(Fraction(str(x))) for x in row[:3])
        n = float(np.hypot(h0, h1))
        if n:
            old_A.append((h0 / n, h1 / n))
            old_b.append(c / n)
    t = Tunnel.from_rows(rows)
    assert np.array_equal(t.A, np.array(old_A)) and np.array_equal(t.b, np.array(old_b))


@pytest.mark.parametrize("margin", [
    "v*v/(2*B) + V*v/B + D_s + (A/B + 1)*(A*eps*eps/2 + eps*(v + V))",
    "D_s + eps*v", "1/3 + 1/7 + v/3", "2*D_s", "-(v - 1/10)*(v + 1/3) + B/A"])
def test_a_custom_margin_over_many_speeds_is_the_scalar_value_bit_for_bit(margin):
    from rimmp_fm.lang.margin import value
    from rimmp_fm.motion.supervisor import custom_margin
    from motion_cases import CORRIDOR
    spec = rimmp_fm.load_spec(CORRIDOR.replace("delay 0.1",
                                               f"delay 0.1\n  supervisor margin {margin}"))
    robot = spec.robot("R1")
    lim = Limits.of(robot)
    M = custom_margin(robot, lim, 0.8)
    env = {"A": lim.A, "B": lim.B, "eps": lim.eps, "V": 0.8, "D_s": lim.radius}
    vs = np.concatenate([np.linspace(0, lim.vmax, 997), [0.0, lim.vmax, 1e-300]])
    want = np.array([float(value(robot.margin, {**env, "v": float(v)})) for v in vs])
    sup = Supervisor(lim.A, lim.B, lim.eps, 0.8, lim.radius, margin=M)
    assert np.array_equal(sup.S(vs), want)
    assert np.array_equal(sup.S(vs.reshape(-1, 1))[:, 0], want)
    assert float(sup.S(0.3)) == M(0.3) == float(value(robot.margin, {**env, "v": 0.3}))
