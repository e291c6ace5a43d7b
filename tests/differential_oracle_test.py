"""The judge of scripts/differential on answers written by hand: it must flag
each kind of wrong answer and accept the right ones, or the differential test
could pass by seeing nothing."""

import json
import os
import random
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from differential_lib.expression import Undefined, evaluate, parse  # noqa: E402
from differential_lib.generators import generate  # noqa: E402
from differential_lib.oracle import judge  # noqa: E402


def kinds(lhs, rhs, answer, exit_code=None):
    verdict = answer["verdict"]
    code = exit_code if exit_code is not None else (0 if verdict == "PROVED" else 1)
    _, findings = judge(lhs, rhs, code, json.dumps(answer), random.Random(1))
    return [kind for kind, _ in findings]


# sin(x) = cos(x) refuted at 30 degrees, with the values derivcheck shows.
SIN_COS_AT_30 = ({"x": "30"}, "0.5", "0.86602540378443864676372317075293618347140262690519")


def proved(conditions=()):
    return {"verdict": "PROVED", "side_conditions": list(conditions)}


def refuted(degrees, left="0", right="0", **extra):
    c = {"degrees": degrees, "left": left, "right": right, "exact": True}
    c.update(extra)
    return {"verdict": "REFUTED", "side_conditions": [], "counterexample": c}


class Expression(unittest.TestCase):
    def test_syntax_as_in_the_readme(self):
        self.assertAlmostEqual(float(evaluate(parse("2^3^2"), {})), 512)
        self.assertAlmostEqual(float(evaluate(parse("-2^2"), {})), -4)
        self.assertAlmostEqual(float(evaluate(parse("10^-2"), {})), 0.01)
        self.assertAlmostEqual(float(evaluate(parse("sin(30deg) + cos(pi)"), {})), -0.5)
        self.assertAlmostEqual(float(evaluate(parse("1.5*x/3"), {"x": 2})), 1)

    def test_undefined_where_a_divisor_tan_or_sqrt_has_no_value(self):
        for text in ["1/(sin(x)^2 + cos(x)^2 - 1)", "tan(90deg)", "sqrt(sin(x) - 2)", "(cos(x) - 1)^-1"]:
            with self.assertRaises(Undefined, msg=text):
                evaluate(parse(text), {"x": 0})

    def test_generator_is_reproducible_and_parses(self):
        for i in range(200):
            label, lhs, rhs = generate("s", i)
            self.assertEqual((label, lhs, rhs), generate("s", i))
            parse(lhs), parse(rhs)


class Judge(unittest.TestCase):
    def test_right_answers_pass(self):
        self.assertEqual(kinds("sin(x)^2 + cos(x)^2", "1", proved()), [])
        self.assertEqual(kinds("sin(x)^2/sin(x)", "sin(x)", proved(["sin(x)"])), [])
        self.assertEqual(kinds("tan(x)", "sin(x)/cos(x)", proved(["cos(x)"])), [])
        self.assertEqual(kinds("sin(x)", "cos(x)", refuted(*SIN_COS_AT_30)), [])
        self.assertEqual(kinds("sin(x)+10^-45*sin(12*x)", "sin(x)", refuted({"x": "53.130102354156"})), [])
        self.assertEqual(kinds("(sin(x)^2+cos(x)^2-1)/(sin(x)^2+cos(x)^2-1)", "1", {"verdict": "UNPROVED"}), [])

    def test_wrong_verdicts(self):
        self.assertEqual(kinds("sin(x)", "cos(x)", proved()), ["wrong_verdict"])
        self.assertEqual(kinds("sin(x)+10^-45*sin(12*x)", "sin(x)", proved()), ["wrong_verdict"])
        self.assertEqual(kinds("(sin(x)^2+cos(x)^2-1)/(sin(x)^2+cos(x)^2-1)", "1", proved()), ["wrong_verdict"])
        self.assertEqual(kinds("sqrt(sin(x)-2)^2", "sin(x)-2", proved()), ["wrong_verdict"])
        self.assertIn("wrong_verdict", kinds("cos(2*x)", "1 - 2*sin(x)^2", refuted({"x": "30"})))

    def test_lost_side_conditions(self):
        self.assertEqual(kinds("sin(x)^2/sin(x)", "sin(x)", proved()), ["lost_side_condition"])
        self.assertEqual(kinds("tan(x) - 1/(1/tan(x))", "0", proved(["cos(x)"])), ["lost_side_condition"])
        self.assertEqual(kinds("x*(tan(y)-1)^2/(tan(y)-1)^2", "x", proved(["cos(y)"])), ["lost_side_condition"])
        self.assertEqual(kinds("x*(tan(y)-1)^2/(tan(y)-1)^2", "x", proved(["cos(y)", "-1 + tan(y)"])), [])

    def test_bad_counterexamples(self):
        self.assertEqual(kinds("sin(x)", "cos(x)", {"verdict": "REFUTED"}), ["bad_counterexample"])
        self.assertEqual(kinds("sin(x)", "cos(x)", refuted({})), ["bad_counterexample"])
        self.assertEqual(kinds("sin(x)", "cos(x)", refuted({"x": "45"})), ["bad_counterexample"])
        self.assertEqual(kinds("sin(x)", "cos(x)", refuted({"x": "30"}, "0.5", "0.9")), ["bad_counterexample"])
        self.assertEqual(kinds("sqrt(sin(x)-1)^2", "2*sin(x)-1", refuted({"x": "30"})), ["bad_counterexample"])
        self.assertEqual(kinds("cos(x/3)*(tan(x)-1)^2/(tan(x)-1)^2", "0", refuted({"x": "90"})), ["bad_counterexample"])
        self.assertEqual(kinds("sin(x)+10^-45*sin(12*x)", "sin(x)", refuted({"x": "30"})), ["bad_counterexample"])

    def test_exact_counterexample_values_are_read(self):
        exact = refuted({"x": "53.130102354156"}, "0.8", "0.6")
        exact["counterexample_exact"] = {"x": "2*atan(1/2)"}
        self.assertEqual(kinds("sin(x)", "cos(x)", exact), [])
        exact["counterexample_exact"] = {"x": "2*atan(1)"}  # 90 degrees: the sides differ, the values do not fit
        self.assertEqual(kinds("sin(x)", "cos(x)", exact), ["bad_counterexample"])

    def test_a_verdict_that_says_undefined_is_right_only_for_an_undefined_side(self):
        zero_over_zero = "(sin(x)^2+cos(x)^2-1)/(sin(x)^2+cos(x)^2-1)"
        self.assertEqual(kinds(zero_over_zero, "1", {"verdict": "UNDEFINED"}), [])
        self.assertEqual(kinds("sin(x)", "1", {"verdict": "UNDEFINED"}), ["wrong_verdict"])

    def test_exit_codes(self):
        self.assertEqual(kinds("sin(x)", "cos(x)", refuted(*SIN_COS_AT_30), exit_code=0), ["exit_code"])
        self.assertEqual(kinds("1", "1", proved(), exit_code=1), ["exit_code"])
        self.assertEqual(kinds("1", "1", {"verdict": "maybe"}), ["bad_output"])


if __name__ == "__main__":
    unittest.main()
