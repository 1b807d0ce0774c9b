"""What Jupyter and help() show: every public callable has a real
signature; Sim's docstring names every keyword Sim takes; the module
docstring's example runs as printed (doctest)."""

import doctest
import inspect
import re

import pytest

import jamscope

PUBLIC = [jamscope.Sim, jamscope.Sim.step, jamscope.Sim.observe, jamscope.Sim.summary,
          jamscope.Sim.diagram, jamscope.Sim.save_diagram, jamscope.Sim.animate,
          jamscope.sweep, jamscope.check, jamscope.report, jamscope.plot, jamscope.plot_data,
          jamscope.animate, jamscope.save_diagram]


@pytest.mark.parametrize("f", PUBLIC, ids=lambda f: f.__qualname__)
def test_every_public_callable_has_a_signature(f):
    sig = inspect.signature(f)
    assert "args" not in sig.parameters or sig.parameters["args"].kind != \
        inspect.Parameter.VAR_POSITIONAL, (f, sig)
    assert f.__doc__ and len(f.__doc__) > 40


def test_sim_documents_and_takes_every_keyword():
    params = inspect.signature(jamscope.Sim).parameters
    assert len(params) >= 24
    for name, p in params.items():
        assert p.kind == inspect.Parameter.KEYWORD_ONLY, name
        assert re.search(rf"\b{name}\b", jamscope.Sim.__doc__), f"{name} is not documented"
    # Each default is what leaving the keyword out means: the same Sim.
    kw = {n: p.default for n, p in params.items() if p.default is not None}
    a = jamscope.Sim(init="0011011100010", **{k: v for k, v in kw.items() if k != "init"})
    b = jamscope.Sim(init="0011011100010")
    assert repr(a) == repr(b)
    a.step(9)
    b.step(9)
    assert (a.state == b.state).all()
    with pytest.raises(TypeError):
        jamscope.Sim(init="0101", colour="red")


def test_module_example_runs_as_printed():
    failed, tried = doctest.testmod(jamscope, verbose=False)
    assert tried >= 5 and failed == 0


def test_nasch_repr_names_its_parameters():
    r = repr(jamscope.Sim(model="nasch", N=20, init="random:rho=0.3", vmax=3, p=0.1, p0=0.5,
                          seed=4))
    assert "vmax=3 p=0.1 p0=0.5 seed=4" in r and r.endswith("t=0>"), r
    assert "vmax" not in repr(jamscope.Sim(N=20, init="random:rho=0.3"))


def test_sweep_columns_are_arrays():
    """Every column a numpy array, as the docstring says (lane_change too);
    rho is density under the CLI's name, the same array."""
    import numpy as np
    r = jamscope.sweep(model="road2d", N=12, densities=[0.25, 0.5], K=[1, 2],
                       lane_change=["none", "left-first"])
    for key, value in r.items():
        assert isinstance(value, np.ndarray), key
    assert r["lane_change"].dtype.kind == "U" and r["density"] is r["rho"]
    assert list(r["lane_change"][:2]) == ["none", "none"]
