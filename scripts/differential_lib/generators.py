"""Random identities, seeded: identity `index` of `seed` is always the same.
True ones by construction from known formulas, false ones by one small change,
and ones with cancelled divisors, identically zero divisors and powers of
square roots."""

import random
import re


def angle(rng, names):
    """A rational-linear angle: small rational multiples of 1-2 symbols plus
    a multiple of 15 degrees."""
    used = rng.sample(names, rng.choice([1, 1, 2]) if len(names) > 1 else 1)
    forms = ["{}", "{}", "2*{}", "3*{}", "-{}", "-2*{}", "{}/2", "{}/3", "2*{}/3"]
    parts = [rng.choice(forms).format(s) for s in used]
    text = " + ".join(parts).replace("+ -", "- ")
    k = rng.choice([0, 0, 0, 1, 2, 3, 4, 6, -1, -2, -6])
    if k:
        text += f" + {15 * k}deg" if k > 0 else f" - {-15 * k}deg"
    return text


def base_identity(rng, names):
    """A true identity (lhs, rhs) from a known formula."""
    A, B = f"({angle(rng, names)})", f"({angle(rng, names)})"
    c = rng.randint(2, 5)
    sa, ca, ta = f"sin{A}", f"cos{A}", f"tan{A}"
    sb, cb, tb = f"sin{B}", f"cos{B}", f"tan{B}"
    choices = [
        (f"sin({A} + {B})", f"{sa}*{cb} + {ca}*{sb}"),
        (f"cos({A} + {B})", f"{ca}*{cb} - {sa}*{sb}"),
        (f"cos({A} - {B})", f"{ca}*{cb} + {sa}*{sb}"),
        (f"{c}*{sa}^2 + {c}*{ca}^2", f"{c}"),
        (f"cos(2*{A})", rng.choice([f"1 - 2*{sa}^2", f"{ca}^2 - {sa}^2", f"2*{ca}^2 - 1"])),
        (f"sin(2*{A})", f"2*{sa}*{ca}"),
        (ta, f"{sa}/{ca}"),
        (ca, f"sin({A} + 90deg)"),
        (f"{sa}*{sb}", f"(cos({A} - {B}) - cos({A} + {B}))/2"),
        (f"cos(3*{A})", f"4*{ca}^3 - 3*{ca}"),
        (f"sin(3*{A})", f"3*{sa} - 4*{sa}^3"),
        (f"({sa} + {c}*{cb})^2", f"{sa}^2 + {2 * c}*{sa}*{cb} + {c * c}*{cb}^2"),
        (f"tan({A} + {B})", f"({ta} + {tb})/(1 - {ta}*{tb})"),
        (f"cos({A}/2)^2", f"(1 + {ca})/2"),
        (f"1 + {ta}^2", f"1/{ca}^2"),
        (f"sqrt(2)*sin({A} + 45deg)", f"{sa} + {ca}"),
        (f"sin(60deg)*{sa}", f"sqrt(3)/2*{sa}"),
        (f"cos(30deg) + sqrt(12)*{ca}", f"sqrt(3)*(1/2 + 2*{ca})"),
        (f"{sa}/({c} + {cb})", f"({sa}*({c + 1} + sin{B}))/(({c} + {cb})*({c + 1} + sin{B}))"),
        (f"sqrt({c} + {ca})^2", f"{c} + {ca}"),
        (f"sqrt(1 + {sa}^2)^4", f"(1 + {sa}^2)^2"),
        (f"{sa}^2/(1 + {ca})", f"1 - {ca}"),
    ]
    return rng.choice(choices)


def true_identity(rng, names):
    lhs, rhs = base_identity(rng, names)
    roll = rng.random()
    if roll < 0.25:  # a sum or product of two
        l2, r2 = base_identity(rng, names)
        k = rng.randint(2, 4)
        if rng.random() < 0.5:
            return f"{lhs} + {k}*({l2})", f"{rhs} + {k}*({r2})"
        return f"({lhs})*({l2})", f"({rhs})*({r2})"
    if roll < 0.35:
        return rhs, lhs
    return lhs, rhs


def closing(text, open_at):
    depth = 0
    for i in range(open_at, len(text)):
        depth += {"(": 1, ")": -1}.get(text[i], 0)
        if depth == 0:
            return i
    return None


def perturb(rng, text, names):
    """One small change to an expression: a coefficient, a sign, sin for cos,
    an angle shifted by 15 degrees, or a tiny term added."""
    options = []
    for m in re.finditer(r"(?<![\w.])\d+(?!\.)", text):
        n = int(m.group())
        options.append(text[: m.start()] + str(n + 1) + text[m.end():])
    for m in re.finditer(r"(?<=[\w)]) ([+-]) ", text):
        flipped = " - " if m.group(1) == "+" else " + "
        options.append(text[: m.start()] + flipped + text[m.end():])
    for m in re.finditer(r"\b(sin|cos)\(", text):
        other = "cos" if m.group(1) == "sin" else "sin"
        options.append(text[: m.start()] + other + text[m.start() + 3:])
        close = closing(text, m.end() - 1)
        if close is not None:
            options.append(text[:close] + " + 15deg" + text[close:])
    s = rng.choice(names)
    k = rng.choice([12, 7, 3])
    options += [f"{text} + 10^-45*sin({k}*{s})", f"{text} + 10^-40*cos({s})^2", f"2*({text})"]
    return rng.choice(options)


def false_identity(rng, names):
    lhs, rhs = true_identity(rng, names)
    if rng.random() < 0.5:
        return perturb(rng, lhs, names), rhs
    return lhs, perturb(rng, rhs, names)


def sometimes_zero(rng, names):
    A, B = f"({angle(rng, names)})", f"({angle(rng, names)})"
    return rng.choice([f"sin{A}", f"tan{A} - 1", f"cos{A} - cos{B}", f"1 - 2*sin{A}",
                       f"sin{A} + cos{A}", f"2*cos{A} - 1", f"sin{A}*cos{B}", f"tan{A}"])


def identically_zero(rng, names):
    """An expression equal to 0 for every value, written as a sum that does
    not cancel on sight."""
    A, B = f"({angle(rng, names)})", f"({angle(rng, names)})"
    c = rng.randint(2, 4)
    return rng.choice([
        f"sin{A}^2 + cos{A}^2 - 1",
        f"1 - cos{A}^2 - sin{A}^2",
        f"cos(2*{A}) - cos{A}^2 + sin{A}^2",
        f"sin({A} + {B}) - sin{A}*cos{B} - cos{A}*sin{B}",
        f"cos{A}*cos{B} - sin{A}*sin{B} - cos({A} + {B})",
        f"2*sin{A}*cos{A} - sin(2*{A})",
        f"tan{A}*cos{A} - sin{A}",
        f"(sin{A} + cos{A})^2 - 1 - sin(2*{A})",
        f"cos({A} - 90deg) - sin{A}",
        f"sin(3*{A}) - 3*sin{A} + 4*sin{A}^3",
        f"{c}*sin{A}^2 + {c}*cos{A}^2 - {c}",
        f"(1 - cos(2*{A}))/2 - sin{A}^2",
        f"sin{A}^2 - sin{A}^2",
    ])


def with_divisor(rng, side, d):
    """`side` with D written as a divisor that cancels or is zero with it."""
    return rng.choice([
        f"({side})*({d})/({d})",
        f"(({side})*({d}))/({d})",
        f"{side} + ({d})/({d}) - 1",
        f"{side} + 1/({d}) - 1/({d})",
        f"({side})/({d})*({d})",
        f"({side})*({d})^2/({d})^2",
    ])


def cancelled_divisor(rng, names):
    lhs, rhs = true_identity(rng, names) if rng.random() < 0.7 else false_identity(rng, names)
    d = sometimes_zero(rng, names)
    if rng.random() < 0.5:
        return with_divisor(rng, lhs, d), rhs
    return lhs, with_divisor(rng, rhs, d)


def zero_divisor(rng, names):
    lhs, rhs = true_identity(rng, names) if rng.random() < 0.6 else false_identity(rng, names)
    d = identically_zero(rng, names)
    if rng.random() < 0.15:
        return f"({d})/({d})", rng.choice(["1", "5", "0", lhs])
    if rng.random() < 0.5:
        return with_divisor(rng, lhs, d), rhs
    return lhs, with_divisor(rng, rhs, d)


def square_root_power(rng, names):
    A, B = f"({angle(rng, names)})", f"({angle(rng, names)})"
    radicand = rng.choice([
        f"1 + sin{A}^2", f"2 + cos{A}",  # positive
        f"sin{A}", f"cos{A} - 1/2", f"sin{A}*cos{B}", f"cos(2*{A})",  # sometimes negative
        f"sin{A} - 2", f"-1 - cos{A}^2", f"cos{A} - 3",  # always negative
        f"sin{A} - 1",  # zero at isolated points, negative elsewhere
    ])
    e = rng.randint(1, 3)
    k = rng.choice([1, 1, 2, 3])
    lhs = f"sqrt({radicand})^{2 * e}"
    rhs = f"({radicand})^{e}" if e > 1 else f"{radicand}"
    if rng.random() < 0.3:
        rhs = rng.choice([f"{k + 1}*({rhs})", f"{rhs} + 1", "0", f"2*sin{A} - 1"])
    if rng.random() < 0.2:
        lhs, rhs = f"{lhs} + {k}*{rhs}", f"{k + 1}*({rhs})"
    return lhs, rhs


def odd_square_root(rng, names):
    """Identities with square roots of non-constants (odd powers, new
    variables s with s^2 = P in the normal form): true ones, one small change
    of a true one, and ones that hold only where a sign is fixed or only for
    dependent radicands."""
    A, B = f"({angle(rng, names)})", f"({angle(rng, names)})"
    r = rng.choice([f"1 + sin{A}^2", f"2 + cos{A}", f"3 - sin{A}*cos{B}", f"sin{A}", f"cos{A} - 1/2"])
    q = rng.choice([f"2 + cos{B}", f"1 + sin{B}^2"])
    c = rng.randint(2, 5)
    true_ones = [
        (f"sqrt({c * c}*({r}))", f"{c}*sqrt({r})"),
        (f"sqrt({c}*({r}))", f"sqrt({c})*sqrt({r})"),
        (f"sqrt({r})^3", f"({r})*sqrt({r})"),
        (f"1/sqrt({r})", f"sqrt({r})/({r})"),
        (f"(sqrt({r}) + 1)^2", f"{r} + 2*sqrt({r}) + 1"),
        (f"sqrt({r})*sqrt({q})*sqrt({r})", f"({r})*sqrt({q})"),
        (f"(sqrt({r}) - sqrt({q}))*(sqrt({r}) + sqrt({q}))", f"{r} - ({q})"),
        (f"sqrt(({q})^2)", f"{q}"),
    ]
    roll = rng.random()
    if roll < 0.55:
        return rng.choice(true_ones)
    if roll < 0.85:
        lhs, rhs = rng.choice(true_ones)
        if rng.random() < 0.5:
            return perturb(rng, lhs, names), rhs
        return lhs, perturb(rng, rhs, names)
    return rng.choice([
        (f"sqrt(cos{A}^2)", f"cos{A}"),
        (f"sqrt(1 - cos{A}^2)", f"sin{A}"),
        (f"sqrt(sin{A})*sqrt(cos{B})", f"sqrt(sin{A}*cos{B})"),
        (f"sqrt({r})", f"-sqrt({r})"),
    ])


GENERATORS = [
    ("true", true_identity, 3),
    ("false", false_identity, 3),
    ("cancelled_divisor", cancelled_divisor, 2),
    ("zero_divisor", zero_divisor, 2),
    ("square_root", square_root_power, 2),
    ("odd_square_root", odd_square_root, 2),
]


def generate(seed, index):
    rng = random.Random(f"{seed}:{index}")
    names = ["x", "y", "z"][: rng.choice([1, 1, 2, 2, 3])]
    label, make, _ = rng.choices(GENERATORS, weights=[w for _, _, w in GENERATORS])[0]
    lhs, rhs = make(rng, names)
    return label, lhs, rhs
