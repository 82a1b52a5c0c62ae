"""Builder limitations met while writing HEVCooling.Refrigeration, as minimal reproductions.

Open limitations are expected failures (xfail, not strict): the refrigeration models are written
around them in standard Modelica (docs/refrigeration.md, "Builder notes"); when the builder is fixed
they start to pass and the work-arounds can go. Fixed ones stay as regression tests.
"""


import pytest

from hevcool import fmu_builder
from hevcool.fmu_builder.causalize import causalize
from hevcool.fmu_builder.flatten import flatten_model
from hevcool.fmu import simulate

#: a medium interface and the medium M2 (f = 3 x), shared by the libraries below
MEDIA = '''  partial package PartialM
    replaceable partial function f
      input Real x;
      output Real y;
    end f;
  end PartialM;
  package M2
    function f
      input Real x;
      output Real y;
    algorithm
      y := 3*x;
    end f;
  end M2;
'''

CHAIN = '''within;
package Chain "A redeclared package passed on through two component levels"
''' + MEDIA + '''  model Inner
    replaceable package Medium = PartialM;
    Real x = 1.5;
    Real y;
  equation
    y = Medium.f(x);
  end Inner;
  model Mid
    replaceable package Medium = PartialM;
    Inner c(redeclare package Medium = Medium);
  end Mid;
  model Top "y = 4.5 expected"
    replaceable package Medium = M2 constrainedby PartialM;
    Mid m(redeclare package Medium = Medium);
    output Real y;
  equation
    y = m.c.y;
  end Top;
  model TopOneLevel "y = 4.5 expected: works"
    replaceable package Medium = M2 constrainedby PartialM;
    Inner c(redeclare package Medium = Medium);
    output Real y;
  equation
    y = c.y;
  end TopOneLevel;
end Chain;
'''

EXTENDS = '''within;
package Variant "A package redeclared in an extends clause, passed on to a component"
''' + MEDIA + '''  package M1
    function f
      input Real x;
      output Real y;
    algorithm
      y := 2*x;
    end f;
  end M1;
  model Inner
    replaceable package Medium = PartialM;
    parameter Real x = 1.5;
    Real y;
  equation
    y = Medium.f(x);
  end Inner;
  model Base "y = 2 x"
    replaceable package Medium = M1 constrainedby PartialM;
    parameter Real x = 1.5 "Argument";
    Inner c(redeclare package Medium = Medium, x = x);
    output Real y "Result";
  equation
    y = c.y;
  end Base;
  model Top "y = 3 x with x = 2"
    extends Base(redeclare package Medium = M2, x = 2.0);
  end Top;
  model TopOwn "as Top, with a declaration of its own"
    extends Base(redeclare package Medium = M2, x = 2.0);
    parameter Real z = 4.0 "Own parameter";
  end TopOwn;
end Variant;
'''

ALIAS = '''within;
package AliasStart "The torn alias carries its own start (0), not the start of the variable it aliases"
  model Sub
    input Real p "bound by the parent to its p, which has start 1e5";
    Real y;
  equation
    y = log(p) + p/1e5;
  end Sub;
  model Top
    input Real u(start = 12.0) "input";
    output Real p(start = 1.0e5) "pressure, start given here";
    Sub a(p = p);
    Sub b(p = p);
  equation
    a.y + b.y = u;
  end Top;
end AliasStart;
'''


def _library(tmp_path, name, text):
    folder = tmp_path / name
    folder.mkdir()
    (folder / "package.mo").write_text(text)
    return folder


def test_one_level_redeclare_works(tmp_path):
    lib = _library(tmp_path, "Chain", CHAIN)
    flat = flatten_model(lib, "Chain.TopOneLevel")
    assert any("3*c.x" in str(e) for e in flat.equations)


@pytest.mark.xfail(reason="pymoca 0.12: a redeclare chained through two component levels reaches the partial "
                          "package (KeyError: MX(y) in the CasADi generator)", strict=False)
def test_two_level_redeclare_chain(tmp_path):
    lib = _library(tmp_path, "Chain", CHAIN)
    flat = flatten_model(lib, "Chain.Top")
    assert any("3*m.c.x" in str(e) for e in flat.equations)


def test_package_redeclared_by_extends_reaches_the_components(tmp_path):
    """``extends Base(redeclare package Medium = M2)``: pymoca 0.12 alone leaves the component on
    the base's default M1; the builder extends a copy of the base with M2 (flatten.py). The
    other modifiers apply, the causality is inherited, and the base itself keeps M1."""
    lib = _library(tmp_path, "Variant", EXTENDS)
    base = flatten_model(lib, "Variant.Base")
    assert any("2*c.x" in str(e) for e in base.equations), base.equations
    for name, own in (("Variant.Top", {}), ("Variant.TopOwn", {"z": 4.0})):
        top = flatten_model(lib, name)
        assert any("3*c.x" in str(e) for e in top.equations), (name, top.equations)
        assert {p.name: p.value for p in top.parameters if p.name in ("x", "z")} == {"x": 2.0, **own}
        assert [(a.name, a.description) for a in top.algebraics if a.output] == [("y", "Result")]


def test_tear_start_from_the_alias_that_declares_it(tmp_path, monkeypatch):
    lib = _library(tmp_path, "AliasStart", ALIAS)
    flat = flatten_model(lib, "AliasStart.Top")
    causal = causalize(flat)
    tear = flat.algebraics[causal.tears[0]]
    monkeypatch.setitem(fmu_builder.FMUS, "AliasTop", "AliasStart.Top")
    fmu, _ = fmu_builder.build_fmu("AliasTop", out_dir=tmp_path / "out", library=lib, force=True)
    p = simulate(fmu, 1.0, outputs=["p"])["p"].iloc[-1]
    assert tear.start == 1.0e5 and p > 0
