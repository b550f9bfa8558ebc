"""The report's "Mechanism" section: each suspension's linkage at extension, sag and full bump.

The study's manifest names each member's template and its fixed ``set:``
overrides; the drawing is the kinetostatic position solution of those (paper
Fig. 3-4 style), the same one the multibody runs start from. Factor levels are
not drawn: one picture per suspension as the study defines it.
"""
from __future__ import annotations

from suspension.analysis import html as h


def mechanism_section(w) -> None:
    """Add the section to the report writer ``w``; a template that no longer loads becomes a note."""
    from suspension.config.scenarios import load_tire
    from suspension.config.templates import load_suspension
    from suspension.core.errors import SuspensionError
    from suspension.figures.mechanism import mechanism_figure

    members = w.study.get("suspensions") or {}
    if not isinstance(members, dict) or not members:
        return
    s = w.page.section("Mechanism")
    templates, radius = [], {}
    for name, member in members.items():
        try:
            t = load_suspension(member["template"], member.get("set") or None, override_prefix=f"{name}.")
            radius[t.name] = 1000.0 * load_tire(t.params["tire"], near=t.file)[1]["radius_m"]
        except (SuspensionError, KeyError, TypeError) as err:
            s.append(h.para(f"{name}: not drawn: {err}", "warn"))
            continue
        templates.append(t)
    if templates:
        s.append(h.para("Each linkage at full extension (dotted), at the kinetostatic static sag (solid) "
                        "and at full bump (dashed), with the unloaded tire; below, a close-up of the shock "
                        "and its links. Frame-fixed joints are grey triangles."))
        w.figure(s, "mechanism", mechanism_figure, templates, radius_mm=radius)
