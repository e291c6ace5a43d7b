#!/usr/bin/python3
"""The pre-commit hook and the CI examples, run offline.

Runs the entry of every hook of .pre-commit-hooks.yaml on the files its
`files` pattern selects, and every derivcheck command of
docs/ci-github-actions.yml and docs/ci-gitlab.yml (their install steps need
the network and are not run), with the built derivcheck first on PATH, in a
scratch copy of derivations/: once as shipped (all proved) and once with a
refuted derivation added (the hook and the gate fail, the reports are still
written).

Usage: install_ci_examples_test.py DERIVCHECK SOURCE_DIR
"""
import glob
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ElementTree

import yaml

binary, source = os.path.abspath(sys.argv[1]), sys.argv[2]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def load(name):
    with open(os.path.join(source, name), encoding="utf-8") as f:
        return yaml.safe_load(f)


def github_commands():
    workflow = load("docs/ci-github-actions.yml")
    return [step["run"] for job in workflow["jobs"].values() for step in job["steps"]
            if step.get("run", "").startswith("derivcheck ")]


def gitlab_commands():
    pipeline = load("docs/ci-gitlab.yml")
    return [line for job in pipeline.values() if isinstance(job, dict)
            for line in job.get("script", []) if line.startswith("derivcheck ")]


def run(command, cwd, path):
    env = dict(os.environ, PATH=path + os.pathsep + os.environ.get("PATH", ""))
    return subprocess.run(["bash", "-c", command], cwd=cwd, env=env, capture_output=True, text=True)


hooks = load(".pre-commit-hooks.yaml")
check(any(h["id"] == "derivcheck-verify" for h in hooks), "no derivcheck-verify hook")
github, gitlab = github_commands(), gitlab_commands()
check(len(github) == 2, f"expected the annotations and SARIF commands, found {github}")
check(len(gitlab) == 2, f"expected --version and the JUnit command, found {gitlab}")

with tempfile.TemporaryDirectory() as scratch:
    bin_dir = os.path.join(scratch, "bin")
    os.mkdir(bin_dir)
    os.symlink(binary, os.path.join(bin_dir, "derivcheck"))
    work = os.path.join(scratch, "repo")
    shutil.copytree(os.path.join(source, "derivations"), os.path.join(work, "derivations"))
    with open(os.path.join(work, "pyproject.toml"), "w") as f:
        f.write("[project]\nname = 'not a derivation'\n")

    for refuted in [False, True]:
        if refuted:
            shutil.copy(os.path.join(source, "tests/teaching/sign-in-the-result.toml"),
                        os.path.join(work, "derivations/zz-refuted.toml"))
        label = "with a refuted file" if refuted else "as shipped"
        files = sorted(os.path.relpath(p, work) for p in glob.glob(f"{work}/**/*.toml", recursive=True))
        for hook in hooks:
            selected = [f for f in files if re.search(hook["files"], f)]
            check("pyproject.toml" not in selected and len(selected) >= 4,
                  f"hook {hook['id']} selects {selected}")
            result = run(" ".join([hook["entry"]] + [shlex.quote(f) for f in selected]), work, bin_dir)
            check(result.returncode == (1 if refuted else 0),
                  f"hook {hook['id']} {label}: exit {result.returncode}: {result.stderr[:300]}")

        annotations, sarif = github
        result = run(annotations, work, bin_dir)
        check(result.returncode == (1 if refuted else 0), f"{annotations!r} {label}: exit {result.returncode}")
        check(("::error" in result.stdout) == refuted, f"{annotations!r} {label}: annotations {result.stdout[:300]!r}")
        result = run(sarif, work, bin_dir)
        check(result.returncode == 0, f"{sarif!r} {label}: exit {result.returncode}: {result.stderr[:300]}")
        with open(os.path.join(work, "derivcheck.sarif"), encoding="utf-8") as f:
            log = json.load(f)
        results = [r for run_ in log["runs"] for r in run_.get("results", [])]
        errors = [r for r in results if r.get("level") == "error"]
        check(bool(errors) == refuted, f"SARIF {label}: {len(errors)} error results")

        version, junit = gitlab
        result = run(version, work, bin_dir)
        check(result.returncode == 0 and "commit" in result.stdout, f"{version!r}: {result.stdout!r}")
        result = run(junit, work, bin_dir)
        check(result.returncode == (1 if refuted else 0), f"{junit!r} {label}: exit {result.returncode}")
        root = ElementTree.parse(os.path.join(work, "derivcheck-junit.xml")).getroot()
        failed = root.findall(".//failure")
        check(bool(failed) == refuted, f"JUnit {label}: {len(failed)} failures")

print(f"{len(hooks)} hook, {len(github)} GitHub and {len(gitlab)} GitLab commands run offline")
sys.exit(1 if failures else 0)
