"""The NLDE dp/dt = D d2(p^nu)/dx2 by the method of lines, beside its exact q-Gaussian source
solution: `anomdiff nlde` from Python (docs/nlde.md)."""

import json as _json

from . import _anomdiff

__all__ = ["solve"]


def solve(nu, D=1.0, t0=1.0, t=10.0, *, cells=None, mesh=None, self_similar=None, accuracy=None,
          mass=1.0, order=None, gamma=False, half_line=False, initial="exact", rtol=None,
          atol=None, times=None, profile=None):
    """Solves from t0 to t; returns the fields of `anomdiff nlde --json` (error_l1, mass_final,
    gamma_measured, steps, outputs, ...) plus numpy arrays x, p and p_exact at t (and in each
    entry of "outputs" at its time).

    Each argument is the command's option of the same name; None leaves the command's default:
    accuracy 1e-6 (the solver picks meshes, order and tolerances) unless cells, rtol, atol or
    order fix the discretisation. self_similar: None (auto), True or False (physical mode).
    times: extra output times in (t0, t]. profile: a two-column "x p" file of initial data.
    """
    mode = {None: "auto", True: "self-similar", False: "physical"}[self_similar]
    text, profiles = _anomdiff.nlde_solve(
        float(nu), float(D), float(t0), float(t), float(mass),
        cells=None if cells is None else int(cells),
        mesh="" if mesh is None else str(mesh),
        mode=mode,
        accuracy=None if accuracy is None else float(accuracy),
        order=None if order is None else int(order),
        gamma=bool(gamma),
        half_line=bool(half_line),
        initial=str(initial),
        rtol=None if rtol is None else float(rtol),
        atol=None if atol is None else float(atol),
        times="" if times is None else ",".join(repr(float(v)) for v in times),
        profile="" if profile is None else str(profile),
    )
    result = _json.loads(text)
    from . import _provenance
    result["provenance"] = _provenance("nlde", "anomdiff.nlde.solve", nu=nu, D=D, t0=t0, t=t)
    for entry, (x, p, p_exact) in zip(result["outputs"], profiles):
        entry.update(x=x, p=p, p_exact=p_exact)
    last = result["outputs"][-1]
    result.update(x=last["x"], p=last["p"], p_exact=last["p_exact"])
    return result
