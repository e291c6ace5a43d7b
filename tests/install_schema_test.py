#!/usr/bin/python3
"""docs/derivation.schema.json against the files and the loader.

1. The schema is a valid JSON Schema (draft 2020-12) and every key it
   describes has a description.
2. Every shipped derivation, every test derivation and every skeleton of
   `derivcheck new` is valid (TOML read by tomllib, checked as JSON).
3. A sample of edits that the schema rejects is rejected by the loader too:
   `derivcheck verify` exits 65 with a positioned error for each.

Usage: install_schema_test.py DERIVCHECK SOURCE_DIR
"""
import glob
import os
import subprocess
import sys
import tempfile
import tomllib

import jsonschema

binary, source = sys.argv[1], sys.argv[2]
failures = []


def fail(message):
    failures.append(message)
    print("FAIL:", message)


with open(os.path.join(source, "docs/derivation.schema.json"), encoding="utf-8") as f:
    import json

    schema = json.load(f)
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)


def undescribed(node, path):
    """Paths of keys under `properties` whose schema has no description (the
    per-method conditions under allOf only narrow keys described above)."""
    if isinstance(node, dict):
        for key, value in node.get("properties", {}).items():
            if isinstance(value, dict) and "description" not in value:
                yield f"{path}/properties/{key}"
        for key, value in node.items():
            if key != "allOf":
                yield from undescribed(value, f"{path}/{key}")
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from undescribed(value, f"{path}/{i}")


for path in undescribed(schema, "#"):
    fail(f"schema key without a description: {path}")

files = sorted(glob.glob(os.path.join(source, "derivations/*.toml")))
files += sorted(glob.glob(os.path.join(source, "tests/teaching/*.toml")))
files += sorted(glob.glob(os.path.join(source, "tests/golden/*.toml")))
if len(files) < 15:
    fail(f"only {len(files)} derivation files found under {source}")
for path in files:
    with open(path, "rb") as f:
        data = tomllib.load(f)
    for error in validator.iter_errors(data):
        fail(f"{path}: {'/'.join(map(str, error.absolute_path))}: {error.message}")

skeletons = 0
for method in ["spherical", "matrix-product", "substitution"]:
    for sequence in ["xyz", "zyx", "zxz", "yxy"]:
        run = subprocess.run([binary, "new", method, "--sequence", sequence], capture_output=True)
        if run.returncode != 0:
            fail(f"new {method} --sequence {sequence} exited {run.returncode}")
            continue
        for error in validator.iter_errors(tomllib.loads(run.stdout.decode())):
            fail(f"new {method} {sequence}: {error.message}")
        skeletons += 1

# Edits of shipped files, each one the schema rejects: (file, old, new).
spherical = "derivations/tewinkel-1963-spherical.toml"
product = "derivations/harris-1962-matrix-product.toml"
substitution = "derivations/harris-1962-substitution.toml"
edits = [
    (spherical, 'format = 1', 'format = 2'),
    (spherical, 'format = 1', 'format = "1"'),
    (spherical, 'method = "spherical"', 'method = "spheres"'),
    (spherical, 'method = "spherical"', 'method = "spherical"\ncolour = "red"'),
    (spherical, 'title = ', 'titel = '),
    (spherical, "tex = '\\omega'", "tex = 7"),
    (spherical, "domain = ['0deg', '90deg']", "domain = ['0deg']"),
    (spherical, 'rule = "right-triangle"', 'rule = "right-angle"'),
    (spherical, 'new = ["x", "y", "z"]', 'new = ["x", "y"]'),
    (spherical, '"x*" = { axis = "x" }', '"x*" = { axis = "w" }'),
    (spherical, 'target = "a11"', 'target = "a14"'),
    (spherical, 'equation = "(4)"', 'equation = "(4)"\nfigur = 4'),
    (product, 'rotation-matrix = "R"', 'rotation-matrix = "R"\naxes = { new = ["x", "y", "z"], old = ["a", "b", "c"] }'),
    (product, 'target = "p11"', 'target = "P11"'),
    (substitution, 'coordinates = ["xs", "ys", "zs"]', 'coordinates = ["xs", "ys"]'),
    (substitution, 'defines = "x"', 'defined = "x"'),
]
with tempfile.TemporaryDirectory() as scratch:
    for i, (name, old, new) in enumerate(edits):
        with open(os.path.join(source, name), encoding="utf-8") as f:
            text = f.read()
        if text.count(old) < 1:
            fail(f"edit {i}: {old!r} is not in {name}")
            continue
        text = text.replace(old, new, 1)
        edited = os.path.join(scratch, f"edit-{i}.toml")
        with open(edited, "w", encoding="utf-8") as f:
            f.write(text)
        if validator.is_valid(tomllib.loads(text)):
            fail(f"edit {i} ({old!r} -> {new!r}): the schema accepts it")
        run = subprocess.run([binary, "verify", edited], capture_output=True, text=True)
        if run.returncode != 65 or f"{edited}:" not in run.stderr:
            fail(f"edit {i} ({old!r} -> {new!r}): verify exited {run.returncode}, "
                 f"stderr {run.stderr[:300]!r}")

print(f"{len(files)} derivation files and {skeletons} skeletons valid; "
      f"{len(edits)} edits rejected by both the schema and the loader")
sys.exit(1 if failures else 0)
