"""simulate uses a robot's own ``supervisor margin``: a margin the lemmas refute
lets the robot run into a head-on obstacle while it moves; the seed's margin,
written as a custom margin, keeps it passively safe."""

import rimmp_fm
from rimmp_fm.certify.braking import certs
from rimmp_fm.check.brakingmargin import MARGIN_ID
from rimmp_fm.certify.braking.obligations import lemma_set
from rimmp_fm.motion import head_on, simulate

from motion_cases import CORRIDOR

V = 0.8
SEED_MARGIN = "v*v/(2*B) + V*v/B + D_s + (A/B + 1)*(A*eps*eps/2 + eps*(v + V))"


def corridor(margin: str):
    text = CORRIDOR.replace("delay 0.1", f"delay 0.1\n  supervisor margin {margin}")
    spec = rimmp_fm.load_spec(text)
    return spec, rimmp_fm.plan(spec)


def run(spec, plan, seed):
    return simulate(spec, plan=plan, seed=seed, dt=0.05, moving_speed=V,
                    obstacles=lambda route, rng: [head_on(route, rng, V, radius=0.3,
                                                          robot_speed=1.0, lateral=0.1)])


def verdict(spec):
    lem = next(lem for _, lem in lemma_set(spec)[0] if lem.id == MARGIN_ID)
    return certs.check(lem, certs.certificate_for(lem)).status


def test_a_refuted_margin_collides_in_simulation():
    spec, plan = corridor("D_s + eps*v")
    assert verdict(spec) == "refuted"
    runs = [run(spec, plan, seed) for seed in range(4)]
    assert all(r.active_collisions for r in runs)
    assert all(r.invariant_violations > 0 and not r.ok for r in runs)


def test_the_seed_margin_as_a_custom_margin_stays_passively_safe():
    spec, plan = corridor(SEED_MARGIN)
    assert verdict(spec) == "certified"
    for seed in range(4):
        r = run(spec, plan, seed)
        assert not r.active_collisions and r.invariant_violations == 0 and r.ok
