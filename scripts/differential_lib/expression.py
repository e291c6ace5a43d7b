"""derivcheck's expression syntax (README "Expression syntax"), parsed and
evaluated here independently of derivcheck: the text as written, no
simplification, with mpmath at 80 digits, Undefined where a divisor, a tan's
cosine or a negative power's base is zero or a radicand is negative."""

import re
from fractions import Fraction

import mpmath

mp = mpmath.mp
mp.dps = 80
# A value below this in magnitude is zero: an identically zero expression
# evaluates to about 1e-78 at 80 digits, a nonzero one at a random point is
# far larger. No generated divisor has a tiny constant factor.
ZERO = mpmath.mpf("1e-40")


class Undefined(Exception):
    """The expression has no real value at this point."""


class SyntaxProblem(Exception):
    pass


FUNCTIONS = ("sin", "cos", "tan", "sqrt", "atan")  # atan: only in counterexample values
TOKEN = re.compile(r"\s*(?:(\d+(?:\.\d+)?)(deg|°)?|([A-Za-z_][A-Za-z0-9_]*)|(π)|(\S))")


def tokenize(text):
    tokens, at = [], 0
    while at < len(text):
        if text[at:].strip() == "":
            break
        m = TOKEN.match(text, at)
        if not m:
            raise SyntaxProblem(f"cannot read {text[at:]!r}")
        number, degrees, name, pi, other = m.groups()
        if number is not None:
            tokens.append(("num", number, bool(degrees)))
        elif name is not None:
            tokens.append(("name", name))
        elif pi is not None:
            tokens.append(("name", "pi"))
        else:
            tokens.append(("op", other))
        at = m.end()
    tokens.append(("end",))
    return tokens


class Parser:
    """sum := product (('+'|'-') product)*; product := unary (('*'|'/') unary)*;
    unary := '-' unary | power; power := primary ('^' unary)?  (right-assoc,
    binds tighter than unary minus, as in the README)."""

    def __init__(self, text):
        self.tokens, self.at = tokenize(text), 0

    def peek(self):
        return self.tokens[self.at]

    def take(self):
        t = self.tokens[self.at]
        self.at += 1
        return t

    def expect(self, op):
        t = self.take()
        if t != ("op", op):
            raise SyntaxProblem(f"expected {op!r}, got {t!r}")

    def parse(self):
        e = self.sum()
        if self.peek() != ("end",):
            raise SyntaxProblem(f"unexpected {self.peek()!r}")
        return e

    def sum(self):
        e = self.product()
        while self.peek() in (("op", "+"), ("op", "-")):
            op = self.take()[1]
            e = ("add" if op == "+" else "sub", e, self.product())
        return e

    def product(self):
        e = self.unary()
        while self.peek() in (("op", "*"), ("op", "/")):
            op = self.take()[1]
            e = ("mul" if op == "*" else "div", e, self.unary())
        return e

    def unary(self):
        if self.peek() == ("op", "-"):
            self.take()
            return ("neg", self.unary())
        if self.peek() == ("op", "+"):
            self.take()
            return self.unary()
        return self.power()

    def power(self):
        base = self.primary()
        if self.peek() == ("op", "^"):
            self.take()
            return ("pow", base, self.unary())
        return base

    def primary(self):
        t = self.take()
        if t[0] == "num":
            return ("deg", Fraction(t[1]), t[1]) if t[2] else ("num", Fraction(t[1]))
        if t[0] == "name":
            if t[1] in FUNCTIONS and self.peek() == ("op", "("):
                self.take()
                argument = self.sum()
                self.expect(")")
                return ("call", t[1], argument)
            return ("pi",) if t[1] == "pi" else ("sym", t[1])
        if t == ("op", "("):
            e = self.sum()
            self.expect(")")
            return e
        raise SyntaxProblem(f"unexpected {t!r}")


def parse(text):
    return Parser(text).parse()


def symbols_of(e, found=None):
    found = set() if found is None else found
    if e[0] == "sym":
        found.add(e[1])
    for part in e[1:]:
        if isinstance(part, tuple):
            symbols_of(part, found)
    return found


PRECEDENCE = {"add": 1, "sub": 1, "mul": 2, "div": 2, "neg": 3, "pow": 4}
OPERATOR = {"add": " + ", "sub": " - ", "mul": "*", "div": "/", "pow": "^"}


def show(e, outer=0):
    """A text of a parsed expression in the same syntax, for messages."""
    kind = e[0]
    if kind == "num":
        text = str(e[1])
        return f"({text})" if "/" in text and outer > 1 else text
    if kind == "deg":
        return e[2] + "deg"
    if kind in ("pi", "sym"):
        return "pi" if kind == "pi" else e[1]
    if kind == "call":
        return f"{e[1]}({show(e[2])})"
    own = PRECEDENCE[kind]
    if kind == "neg":
        text = "-" + show(e[1], own)
    elif kind == "pow":
        text = show(e[1], own + 1) + "^" + show(e[2], own)
    else:
        text = show(e[1], own) + OPERATOR[kind] + show(e[2], own + 1)
    return f"({text})" if own < outer or (own == outer and kind == "neg") else text


def constant_integer(e):
    """The integer an exponent is written as (2, -1, (-3)), or None."""
    if e[0] == "num" and e[1].denominator == 1:
        return int(e[1])
    if e[0] == "neg":
        n = constant_integer(e[1])
        return None if n is None else -n
    return None


def evaluate(e, point):
    """The value of `e` at `point` (symbol -> radians); Undefined where a
    divisor, a tan's cosine or a negative power's base is zero, or a square
    root's radicand is negative."""
    kind = e[0]
    if kind == "num":
        return mpmath.mpf(e[1].numerator) / e[1].denominator
    if kind == "deg":
        return mpmath.mpf(e[1].numerator) / e[1].denominator * mp.pi / 180
    if kind == "pi":
        return +mp.pi
    if kind == "sym":
        return point[e[1]]
    if kind == "neg":
        return -evaluate(e[1], point)
    if kind == "add":
        return evaluate(e[1], point) + evaluate(e[2], point)
    if kind == "sub":
        return evaluate(e[1], point) - evaluate(e[2], point)
    if kind == "mul":
        return evaluate(e[1], point) * evaluate(e[2], point)
    if kind == "div":
        divisor = evaluate(e[2], point)
        if abs(divisor) < ZERO:
            raise Undefined(f"the divisor {show(e[2])} is zero")
        return evaluate(e[1], point) / divisor
    if kind == "pow":
        base = evaluate(e[1], point)
        n = constant_integer(e[2])
        if n is not None:
            if n < 0 and abs(base) < ZERO:
                raise Undefined(f"the base {show(e[1])} of a negative power is zero")
            if n < 0 and abs(n) > 10000:
                raise Undefined("exponent too large")
            return base**n
        exponent = evaluate(e[2], point)
        if base < ZERO:
            raise Undefined(f"the base {show(e[1])} of a non-integer power is not positive")
        return base**exponent
    if kind == "call":
        argument = evaluate(e[2], point)
        name = e[1]
        if name == "sin":
            return mpmath.sin(argument)
        if name == "cos":
            return mpmath.cos(argument)
        if name == "tan":
            if abs(mpmath.cos(argument)) < ZERO:
                raise Undefined(f"tan({show(e[2])}) at a pole")
            return mpmath.tan(argument)
        if name == "sqrt":
            if argument < -ZERO:
                raise Undefined(f"the radicand {show(e[2])} is negative")
            return mpmath.sqrt(max(argument, mpmath.mpf(0)))
        if name == "atan":
            return mpmath.atan(argument)
    raise SyntaxProblem(f"cannot evaluate {e!r}")


def divisors_of(e, found=None):
    """Every divisor as written: a '/' right side, a negative power's base, a
    tan's cosine."""
    found = [] if found is None else found
    kind = e[0]
    if kind == "div":
        found.append(e[2])
    if kind == "pow":
        n = constant_integer(e[2])
        if n is not None and n < 0:
            found.append(e[1])
    if kind == "call" and e[1] == "tan":
        found.append(("call", "cos", e[2]))
    for part in e[1:]:
        if isinstance(part, tuple):
            divisors_of(part, found)
    return found


def try_evaluate(e, point):
    try:
        return evaluate(e, point), None
    except Undefined as why:
        return None, str(why)
    except (ZeroDivisionError, OverflowError, ValueError) as why:
        return None, f"no value ({why})"
