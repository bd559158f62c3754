#!/usr/bin/env python3
"""The engine's module graph (docs/architecture.md): every #include between
modules must go down the layers, so the graph has no cycle, and the front
ends must not include the engine's private headers, nor the whole DEM
material where its narrow view will do; and JSON stays in the scene layer
(and io's text parsing): no other module's public header includes nlohmann.

    python3 tests/arch/module_graph.py SOURCE_DIR
"""
import os
import re
import sys

# Layer of each engine module: a module may include only lower layers.
LAYERS = {
    "base": 0,   # femxdem/error.hpp, linalg.hpp, rng.hpp, settings_table.hpp (+ src/settings_table.cpp)
    "io": 1,
    "dem": 2,
    "fem": 2,
    "coupling": 3,
    "scene": 4,
    "analysis": 4,
    "run": 5,
    "frame": 5,
    "report": 6,  # the report's figures: analysis and frame data of finished runs
}
# Front ends reach the DEM material through its front-end view
# (MacroRun::dem_view(), coupling/dem_run_view.hpp). The whole class only
# where it is spread over processes or measured as a material.
WHOLE_DEM_MATERIAL = "femxdem/coupling/dem_material.hpp"
WHOLE_DEM_MATERIAL_USERS = ("headless/parallel/", "headless/cmd_bench_floor.cpp")
# The run API (MacroRun, checkpoints, replay files) and the layers below the
# scene know no JSON: a scene is parsed into settings structs in scene/.
JSON_HEADER_MODULES = ("io", "scene")
JSON_INCLUDE = re.compile(r'^\s*#\s*include\s+<nlohmann/', re.M)
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def module_of(rel):
    """engine-relative header or source path -> module name."""
    parts = rel.split("/")
    return parts[0] if len(parts) > 1 else "base"


def main(root):
    engine = os.path.join(root, "engine")
    errors = []
    edges = set()
    for top in ("include/femxdem", "src"):
        base = os.path.join(engine, top)
        for dirpath, _, files in os.walk(base):
            for f in files:
                if not f.endswith((".cpp", ".hpp")):
                    continue
                path = os.path.join(dirpath, f)
                rel = os.path.relpath(path, base)
                mod = module_of(rel)
                if mod not in LAYERS:
                    errors.append(f"engine/{top}/{rel}: module '{mod}' has no layer in {__file__}")
                    continue
                text = open(path, encoding="utf-8").read()
                if top == "include/femxdem" and mod not in JSON_HEADER_MODULES and JSON_INCLUDE.search(text):
                    errors.append(f"engine/{top}/{rel}: a public header of '{mod}' includes nlohmann "
                                  f"(JSON belongs to {', '.join(JSON_HEADER_MODULES)})")
                for inc in INCLUDE.findall(text):
                    if inc.startswith("femxdem/"):
                        target = module_of(inc[len("femxdem/"):])
                    elif "/" in inc and inc.split("/")[0] in LAYERS:
                        target = inc.split("/")[0]  # a private header, engine/src/<module>/
                    else:
                        continue  # same-folder or generated include
                    if target == mod:
                        continue
                    if target not in LAYERS:
                        errors.append(f"engine/{top}/{rel}: includes {inc} of unknown module '{target}'")
                        continue
                    edges.add((mod, target))
                    if LAYERS[target] >= LAYERS[mod]:
                        errors.append(
                            f"engine/{top}/{rel}: includes {inc}: module '{mod}' (layer {LAYERS[mod]}) "
                            f"may not depend on '{target}' (layer {LAYERS[target]})")
    # Front ends see the public headers only.
    private = tuple(m + "/" for m in LAYERS if m != "base")
    for front in ("headless", "gui", "bench"):
        for dirpath, _, files in os.walk(os.path.join(root, front)):
            for f in files:
                if not f.endswith((".cpp", ".hpp", ".h")):
                    continue
                path = os.path.join(dirpath, f)
                for inc in INCLUDE.findall(open(path, encoding="utf-8").read()):
                    rel = os.path.relpath(path, root)
                    if inc.startswith(private) and os.path.exists(os.path.join(engine, "src", inc)):
                        errors.append(f"{rel}: includes the engine's private {inc}")
                    if inc == WHOLE_DEM_MATERIAL and not rel.startswith(WHOLE_DEM_MATERIAL_USERS):
                        errors.append(f"{rel}: includes {inc}; a front end uses "
                                      "femxdem/coupling/dem_run_view.hpp (MacroRun::dem_view())")
    for e in errors:
        print("FAIL:", e)
    print(f"{len(edges)} module dependencies, {len(errors)} violations")
    for a, b in sorted(edges):
        print(f"  {a} -> {b}")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")))
