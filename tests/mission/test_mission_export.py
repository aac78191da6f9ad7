"""Strategy exports: JSON outcome graphs, the Mealy machine in HOA, DOT."""
import pytest

from rimmp_fm.mission import synthesize

from mission_cases import SPECS

spot = pytest.importorskip("spot")


@pytest.mark.parametrize("name", ["relay", "tug"])
def test_the_hoa_mealy_machine_has_one_state_per_opponent_node(name):
    res = synthesize(SPECS / f"{name}.rimmp")
    g = res.graph
    aut = spot.automaton(res.to_hoa())
    opponent = "env" if g.owner == "sys" else "sys"
    assert aut.num_states() == 1 + sum(n.turn == opponent for n in g.nodes)
    outs = spot.get_synthesis_output_aps(aut)
    assert outs and all(ap.startswith(g.owner + ":") for ap in outs)
    assert spot.is_deterministic(aut) and spot.is_mealy(aut)


def test_the_mealy_machine_answers_as_the_strategy():
    """Relay: after the environment idles at s = k < 3 the system climbs to k + 1."""
    res = synthesize(SPECS / "relay.rimmp")
    aut = spot.automaton(res.to_hoa())
    d = aut.get_dict()
    answers = set()
    for e in aut.edges():
        text = spot.bdd_format_formula(d, e.cond)
        for k in range(3):
            if f'"env:s={k}"' in text and "!" + f'"env:s={k}"' not in text:
                if f'"sys:s={k + 1}"' in text and "!" + f'"sys:s={k + 1}"' not in text:
                    answers.add(k)
    assert answers == {0, 1, 2}


def test_dot_draws_every_node_and_edge():
    res = synthesize(SPECS / "tug.rimmp")
    dot = res.to_dot()
    assert dot.startswith("digraph counter_strategy {")
    assert dot.count("shape=ellipse") + dot.count("shape=box") == len(res.graph.nodes)
    assert dot.count(" -> n") == len(res.graph.edges) + len(res.graph.initial)


def test_json_nodes_carry_the_mission_state_values():
    res = synthesize(SPECS / "relay.rimmp")
    data = res.to_json()
    states = {tuple(n["state"].items()) for n in data["strategy"]["nodes"]}
    assert states == {(("s", k),) for k in range(4)}
    assert data["mission_graph"]["states"] == 4 and data["check"]["ok"]
