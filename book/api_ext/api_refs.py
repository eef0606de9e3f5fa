"""Resolve a Python cross-reference written with a short name to the one documented object it names.

A docstring or a chapter writes ``:class:`QuarterCar``` or ``{func}`simulate_loop``` (or a type
``params : QuarterCar``) where Sphinx looks only in the current module, or for the exact full name.
When the reference is still unresolved, this looks the name up among every documented Python object
(the API pages of book/api.md) as a full name or as its last components (``quarter_car.QuarterCar``),
of any object type (a type alias is documented as data), and links it when exactly one object matches
(preferring the referring module's own subpackage); otherwise the reference stays unresolved and
``-n`` reports it (tools/check_refs.py lists those).
"""

from __future__ import annotations

from sphinx.util.nodes import make_refnode


def _candidates(objects, name: str, module: str | None) -> list[str]:
    if name in objects:
        return [name]
    # a name re-exported by a package (``suspension.machine.design.Design``) is documented in the module that
    # defines it (``suspension.machine.design.parameters.Design``): the longest package prefix that leaves one
    # object below it ending with the rest of the name
    parts = name.split(".")
    for k in range(len(parts) - 1, 0, -1):
        head, tail = ".".join(parts[:k]), ".".join(parts[k:])
        below = [full for full in objects if full.startswith(head + ".") and full.endswith("." + tail)]
        if len(below) == 1:
            return below
        if below:
            break
    matches = [full for full in objects if full.endswith("." + name)]
    if len(matches) > 1 and module:
        # the nearest: same module, then same subpackage
        for scope in (module, module.rsplit(".", 1)[0]):
            near = [full for full in matches if full.startswith(scope + ".")]
            if near:
                return near
    return matches


def resolve(app, env, node, contnode):
    if node.get("refdomain") != "py":
        return None
    name = node.get("reftarget", "").lstrip("~.")
    if not name:
        return None
    objects = env.get_domain("py").objects
    matches = _candidates(objects, name, node.get("py:module"))
    if len(matches) != 1:
        return None
    obj = objects[matches[0]]
    return make_refnode(app.builder, node["refdoc"], obj.docname, obj.node_id, contnode, matches[0])


def setup(app):
    app.connect("missing-reference", resolve)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
