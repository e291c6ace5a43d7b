#!/usr/bin/python3
"""derivcheck(1) says what --help says, and nothing else.

Every field of `derivcheck --help` and of each `derivcheck COMMAND --help`
(usage, option names with their types and defaults, descriptions, groups,
exit codes) is in the man page; every option the man page lists under a
command is in that command's --help; groff formats it without a warning.

Usage: install_man_page_test.py DERIVCHECK MAN_PAGE
"""
import re
import subprocess
import sys

binary, man_page = sys.argv[1], sys.argv[2]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def deroff(text):
    text = re.sub(r"^\.(?:B|I|TP|PP|SS|SH|br)\b ?", "", text, flags=re.MULTILINE)
    for code in ["\\fB", "\\fR", "\\fI", "\\&"]:
        text = text.replace(code, "")
    return text.replace("\\-", "-").replace("\\e", "\\")


def squeeze(text):
    return " ".join(text.split())


def help_of(command):
    result = subprocess.run([binary] + command + ["--help"], capture_output=True, text=True)
    check(result.returncode == 0, f"{command} --help exited {result.returncode}")
    return result.stdout


# Lines of --help that are about --help itself: the labels of CLI11's
# sections the man page has as sections of its own, and the pointer to it.
OWN_LINES = {"Subcommands:", "Exit status:", "Each command has its own --help; man derivcheck has them all."}


def fields(help_text):
    """The pieces of a CLI11 help text: columns split at runs of spaces."""
    for line in help_text.splitlines():
        line = line.strip()
        if line in OWN_LINES:
            continue
        if line.startswith("Usage: "):
            line = line[len("Usage: "):]
        for field in re.split(r"\s{2,}", line):
            if field:
                yield field


with open(man_page, encoding="utf-8") as f:
    roff = f.read()
man = squeeze(deroff(roff))
sections = {}  # command -> its .SS section
for chunk in roff.split("\n.SS ")[1:]:
    name, _, body = chunk.partition("\n")
    sections[name] = body.split("\n.SH ")[0]

top = help_of([])
listing = top.split("Subcommands:")[1].split("Exit status:")[0]
commands = re.findall(r"^  (\w[\w-]*)\s{2,}", listing, re.MULTILINE)
check(len(commands) >= 7 and "new" in commands, f"commands in --help: {commands}")
check(sorted(commands) == sorted(sections), f"--help lists {commands}, the man page {sorted(sections)}")
for field in fields(top):
    check(squeeze(field) in man, f"--help: {field!r} is not in the man page")

for command in commands:
    text = help_of([command])
    for field in fields(text):
        check(squeeze(field) in man, f"{command} --help: {field!r} is not in the man page")
    section = sections.get(command, "")
    listed = re.findall(r"^\.TP\n\\fB(.*?)\\fR", section, re.MULTILINE)
    check(len(listed) >= 2, f"{command}: the man page lists {listed}")
    for name in listed:
        check(deroff(name) in text, f"{command}: the man page's {deroff(name)!r} is not in --help")

warnings = subprocess.run(["groff", "-man", "-Tutf8", "-ww", "-z", man_page], capture_output=True, text=True)
check(warnings.returncode == 0 and warnings.stderr == "", f"groff: {warnings.stderr[:500]}")
for section in ["NAME", "SYNOPSIS", "OPTIONS", "COMMANDS", "EXIT STATUS"]:
    check(f".SH {section}\n" in roff, f"no {section} section")

print(f"{len(commands)} commands: every --help field is in {man_page}")
sys.exit(1 if failures else 0)
