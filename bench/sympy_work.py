#!/usr/bin/python3
"""The benchmark's work done in SymPy, for bench/compare.

Run with Debian's /usr/bin/python3, where python3-sympy installs SymPy:

  sympy_work.py paper METHOD DERIVATION.toml   the paper's nine rule instances
                                               against its reference matrix R
                                               (M_kappa M_phi M_omega), and R R^T = I
  sympy_work.py chain METHOD N                 R R^T = I for the intrinsic chain
                                               of N rotations about x, y, z, x, ...

  sympy_work.py file METHOD IDENTITIES.txt      every line `lhs = rhs` of the
                                               file `derivcheck prove --file` reads

METHOD is `simplify` or `trigsimp`. Every difference must come out as 0: exit
0 when all do, 1 when one does not (printed), 2 for a usage error.
"""

import re
import sys

import sympy

sys.dont_write_bytecode = True  # no bench/__pycache__
import paper_work  # noqa: E402


def rotation(axis, angle):
    """The passive elementary rotation, as derivcheck's (row i = new axis i)."""
    c, s = sympy.cos(angle), sympy.sin(angle)
    if axis == "x":
        return sympy.Matrix([[1, 0, 0], [0, c, s], [0, -s, c]])
    if axis == "y":
        return sympy.Matrix([[c, 0, -s], [0, 1, 0], [s, 0, c]])
    return sympy.Matrix([[c, s, 0], [-s, c, 0], [0, 0, 1]])


def intrinsic(axes, angles):
    """Rotations about the moving axes: R = M_n ... M_2 M_1."""
    r = sympy.eye(3)
    for axis, angle in zip(axes, angles):
        r = rotation(axis, angle) * r
    return r


def differences_of_gram(r):
    g = r * r.T - sympy.eye(3)
    return [(f"(R*R^T)_{i + 1}{j + 1}", g[i, j]) for i in range(3) for j in range(3)]


def to_sympy(text, names):
    """An expression of the derivation syntax (no '^' in the paper) in SymPy."""
    local = {name: sympy.Symbol(name) for name in names}
    local["pi"] = sympy.pi
    return sympy.sympify(paper_work.in_python_syntax(text), locals=local)


def paper_differences(toml_file):
    axes, names = paper_work.reference(toml_file)
    r = intrinsic(axes, [sympy.Symbol(name) for name in names])
    differences = []
    for row, column, instance in paper_work.rule_instances(toml_file):
        value = to_sympy(instance, names)
        differences.append((f"a{row}{column}", value - r[row - 1, column - 1]))
    return differences + differences_of_gram(r)


def chain_differences(n):
    angles = sympy.symbols(f"t1:{n + 1}")
    return differences_of_gram(intrinsic(paper_work.chain_axes(n), angles))


def file_differences(path):
    """lhs - rhs of every line `lhs = rhs` ('#' comments, blank lines skipped)."""
    differences = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            lhs, rhs = line.split("=")
            names = set(re.findall(r"[A-Za-z_][A-Za-z_0-9]*", line)) - {"sin", "cos", "tan", "sqrt", "pi", "deg"}
            differences.append((f"line {number}", to_sympy(lhs, names) - to_sympy(rhs, names)))
    return differences


def main(argv):
    if len(argv) != 4 or argv[1] not in ("paper", "chain", "file") or argv[2] not in ("simplify", "trigsimp"):
        print(__doc__, file=sys.stderr)
        return 2
    method = sympy.simplify if argv[2] == "simplify" else sympy.trigsimp
    if argv[1] == "file":
        differences = file_differences(argv[3])
    else:
        differences = paper_differences(argv[3]) if argv[1] == "paper" else chain_differences(int(argv[3]))
    failed = [name for name, d in differences if method(d) != 0]
    for name in failed:
        print(f"{argv[2]} did not reduce {name} to 0")
    print(f"sympy {sympy.__version__} {argv[2]}: {len(differences) - len(failed)} of {len(differences)} are 0")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
