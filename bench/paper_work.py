"""The work the comparison runs, read from the derivation file so no system
gets a retyped formula: the paper's nine rule instances with the matrix entry
each must equal, and the axes of the rotation chains.

Used by bench/compare and bench/sympy_work.py (Python 3.11+, stdlib only).
"""

import re
import tomllib

_DEGREES = re.compile(r"(\d+(?:\.\d+)?)\s*deg")


def rule_instances(toml_file):
    """[(row, column, instance text)] for every spherical step, in file order."""
    with open(toml_file, "rb") as f:
        derivation = tomllib.load(f)
    instances = []
    for step in derivation["steps"]:
        target = step["target"]  # "a31": row 3, column 1
        instances.append((int(target[1]), int(target[2]), step["instance"]))
    return instances


def reference(toml_file):
    """(axes, angle names) of the derivation's reference matrix, e.g.
    ("xyz", ["omega", "phi", "kappa"]); only intrinsic conventions occur."""
    with open(toml_file, "rb") as f:
        ref = tomllib.load(f)["reference"]
    if ref.get("convention", "intrinsic") != "intrinsic":
        raise ValueError(f"{toml_file}: the benchmark handles intrinsic reference matrices only")
    return ref["sequence"], list(ref["angles"])


def maxima_product(axes, angles):
    """Intrinsic R = M_n ... M_1 in Maxima, e.g. 'Mz(kappa) . My(phi) . Mx(omega)'."""
    return " . ".join(f"M{axis}({angle})" for axis, angle in reversed(list(zip(axes, angles))))


def in_python_syntax(text):
    """'cos(90deg - phi)' -> 'cos((90*pi/180) - phi)'; '^' -> '**'."""
    return _DEGREES.sub(r"(\1*pi/180)", text).replace("^", "**")


def in_maxima_syntax(text):
    """'cos(90deg - phi)' -> 'cos((90*%pi/180) - phi)'; pi -> %pi."""
    return _DEGREES.sub(r"(\1*%pi/180)", re.sub(r"\bpi\b", "%pi", text))


def chain_axes(n):
    """'xyzxyz...' with n letters: consecutive rotations about different axes."""
    return "".join("xyz"[k % 3] for k in range(n))
