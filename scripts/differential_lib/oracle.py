"""What a correct answer of `derivcheck prove --format json` is, judged by
numerics at random points and at the counterexample, from the text as
written (scripts/differential's docstring lists the rules)."""

import json
import re

import mpmath

from .expression import (ZERO, SyntaxProblem, Undefined, divisors_of, evaluate, mp, parse, show,
                         symbols_of, try_evaluate)

# Sides equal: relative 1e-55, so a false identity whose sides differ by
# 1e-45 (10^-45*sin(12*x)) is not mistaken for a true one.
EQUAL = mpmath.mpf("1e-55")


def equal(a, b):
    return abs(a - b) <= EQUAL * (1 + abs(a) + abs(b))


def degrees_text(point):
    return ", ".join(f"{s} = {mpmath.nstr(v * 180 / mp.pi, 15)}°" for s, v in sorted(point.items()))




def random_point(rng, names):
    # Degrees uniform in (-400, 400), 24 random digits: almost surely no zero
    # of a divisor that is not identically zero.
    return {s: mpmath.mpf(rng.randrange(-4 * 10**26, 4 * 10**26)) / 10**24 * mp.pi / 180 for s in names}


class Sampled:
    """Both sides at random points: where both are defined, and whether one
    side is undefined at every point tried."""

    def __init__(self, lhs, rhs, names, rng, wanted=6, tries=64):
        self.points = []  # (point, left, right)
        self.undefined = {"left": None, "right": None}  # a reason while never defined
        defined = {"left": False, "right": False}
        for attempt in range(tries):
            point = random_point(rng, names)
            values = {}
            for side, e in (("left", lhs), ("right", rhs)):
                values[side], why = try_evaluate(e, point)
                if values[side] is not None:
                    defined[side] = True
                elif self.undefined[side] is None:
                    self.undefined[side] = why
            if values["left"] is not None and values["right"] is not None:
                self.points.append((point, values["left"], values["right"]))
            if len(self.points) >= wanted and attempt >= 7:
                break
        for side in defined:
            if defined[side]:
                self.undefined[side] = None

    def differing(self):
        for point, left, right in self.points:
            if not equal(left, right):
                return point, left, right
        return None


def find_zero(divisor, names, rng, starts=4):
    """A point where `divisor` is defined and zero, by root finding along one
    symbol from random starts; None when none was found."""
    along_names = sorted(symbols_of(divisor))
    for _ in range(starts):
        if not along_names:
            return None
        point = random_point(rng, names)
        along = rng.choice(along_names)

        def f(t):
            p = dict(point)
            p[along] = t
            return evaluate(divisor, p)

        try:
            t = mpmath.findroot(f, point[along], solver="secant", maxsteps=200)
        except (Undefined, ValueError, ZeroDivisionError, OverflowError):
            continue
        point[along] = t
        value, _ = try_evaluate(divisor, point)
        if value is not None and abs(value) < ZERO:
            return point
    return None


def excluded_by(condition, point, along_names):
    """Whether `condition != 0` excludes `point`: it is zero there, has no
    value there, or has a zero within 1e-8 radians along one symbol (roots of
    a high multiplicity are found only that closely)."""
    value, _ = try_evaluate(condition, point)
    if value is None or abs(value) < mpmath.mpf("1e-25"):
        return True
    for along in along_names:

        def f(t):
            p = dict(point)
            p[along] = t
            return evaluate(condition, p)

        try:
            t = mpmath.findroot(f, point[along], solver="secant", maxsteps=200)
        except (Undefined, ValueError, ZeroDivisionError, OverflowError):
            continue
        if abs(t - point[along]) < mpmath.mpf("1e-8"):
            return True
    return False


def angle_value(name, counterexample, exact_values):
    """A counterexample's value of `name` in radians, and whether it is exact
    (an exact_value text, or degrees short enough not to be rounded)."""
    if name in exact_values:
        return evaluate(parse(str(exact_values[name])), {}), True
    degrees = counterexample["degrees"][name]
    if isinstance(degrees, dict):
        if "exact_value" in degrees:
            return evaluate(parse(str(degrees["exact_value"])), {}), True
        degrees = degrees.get("degrees")
    text = str(degrees)
    if not re.fullmatch(r"-?\d+(\.\d+)?", text):
        raise SyntaxProblem(f"degrees {text!r}")
    exact = "." not in text or len(text.split(".")[1]) < 12
    return mpmath.mpf(text) * mp.pi / 180, exact


def judge_counterexample(answer, lhs, rhs, names):
    """Why the counterexample of a REFUTED answer is bad, or None."""
    c = answer.get("counterexample")
    if not isinstance(c, dict) or not isinstance(c.get("degrees"), dict):
        return "REFUTED without a counterexample"
    exact_values = {}
    for source in (c.get("exact_value"), c.get("exact_values"), answer.get("counterexample_exact")):
        if isinstance(source, dict):
            exact_values.update(source)
    missing = [s for s in sorted(names) if s not in c["degrees"] and s not in exact_values]
    if missing:
        return f"the counterexample gives no value for {', '.join(missing)}: {json.dumps(c)}"
    point, all_exact = {}, True
    for s in names:
        try:
            point[s], exact = angle_value(s, c, exact_values)
        except (SyntaxProblem, Undefined, KeyError) as why:
            return f"cannot read the counterexample's value of {s}: {why}"
        all_exact = all_exact and exact
    where = f"at the counterexample {degrees_text(point)}"
    left, why_left = try_evaluate(lhs, point)
    right, why_right = try_evaluate(rhs, point)
    if left is None:
        return f"{where} the left side is undefined: {why_left}"
    if right is None:
        return f"{where} the right side is undefined: {why_right}"
    if equal(left, right):
        return f"{where} the sides are equal: {mpmath.nstr(left, 20)}"
    if all_exact:
        for side, mine in (("left", left), ("right", right)):
            try:
                reported = mpmath.mpf(str(c.get(side)))
            except (ValueError, TypeError):
                return f"{where} the reported {side} value {c.get(side)!r} is not a number"
            if abs(reported - mine) > mpmath.mpf("1e-40") * (1 + abs(mine)):
                return f"{where} the reported {side} value is {c.get(side)}, but it is {mpmath.nstr(mine, 30)}"
    return None


def undefined_everywhere(lhs_text, rhs_text, rng):
    lhs, rhs = parse(lhs_text), parse(rhs_text)
    sampled = Sampled(lhs, rhs, sorted(symbols_of(lhs) | symbols_of(rhs)), rng)
    return any(sampled.undefined.values())


def judge(lhs_text, rhs_text, exit_code, stdout, rng):
    """The verdict of one answer of derivcheck, and the findings (kind, why)
    about it. A verdict that says "undefined" (should one appear) is right
    exactly when a side is undefined everywhere."""
    lhs, rhs = parse(lhs_text), parse(rhs_text)
    names = sorted(symbols_of(lhs) | symbols_of(rhs))
    try:
        answer = json.loads(stdout)
        verdict = answer["verdict"]
    except (ValueError, KeyError, TypeError):
        return None, [("bad_output", f"exit {exit_code}, output is not the JSON answer: {stdout[:300]!r}")]
    findings = []
    says_undefined = isinstance(verdict, str) and "UNDEFINED" in verdict.upper()
    expected_exit = 0 if verdict == "PROVED" else 1
    if verdict not in ("PROVED", "REFUTED", "UNPROVED") and not says_undefined:
        findings.append(("bad_output", f"unknown verdict {verdict!r}"))
    elif exit_code != expected_exit:
        findings.append(("exit_code", f"{verdict} with exit {exit_code}"))
    sampled = Sampled(lhs, rhs, names, rng)
    undefined = [f"the {side} side is undefined at every sampled point ({why})"
                 for side, why in sampled.undefined.items() if why]
    if says_undefined and not undefined:
        findings.append(("wrong_verdict", f"{verdict}, but both sides have values at random points"))
    if verdict == "PROVED":
        if undefined:
            findings.append(("wrong_verdict", "PROVED, but " + "; ".join(undefined)))
        elif (d := sampled.differing()) is not None:
            point, left, right = d
            findings.append(("wrong_verdict", f"PROVED, but at {degrees_text(point)} left = "
                             f"{mpmath.nstr(left, 25)}, right = {mpmath.nstr(right, 25)}"))
        else:
            findings += judge_side_conditions(answer, lhs, rhs, names, rng)
    elif verdict == "REFUTED":
        if sampled.points and sampled.differing() is None and not undefined:
            findings.append(("wrong_verdict", f"REFUTED, but the sides agree at {len(sampled.points)} random points"))
        explicit = undefined and "undefined" in str(answer.get("reason", "")) and "counterexample" not in answer
        if not explicit:
            why = judge_counterexample(answer, lhs, rhs, names)
            if why:
                findings.append(("bad_counterexample", why))
    return verdict, findings


def judge_side_conditions(answer, lhs, rhs, names, rng):
    """A PROVED answer must exclude every zero of every divisor written."""
    conditions = []
    for text in answer.get("side_conditions", []):
        try:
            conditions.append(parse(str(text)))
        except SyntaxProblem:
            return []  # a condition this parser cannot read: not judged
    findings = []
    for divisor in divisors_of(lhs) + divisors_of(rhs):
        zero = find_zero(divisor, names, rng)
        if zero is None:
            continue
        if not any(excluded_by(c, zero, sorted(zero)) for c in conditions):
            shown = answer.get("side_conditions", [])
            findings.append(("lost_side_condition",
                             f"PROVED with side conditions {shown}, but the divisor {show(divisor)} "
                             f"is zero at {degrees_text(zero)}"))
            break
    return findings
