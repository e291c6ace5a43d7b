# pre-commit (https://pre-commit.com) hooks of derivcheck. In a project's
# .pre-commit-config.yaml:
#
#   - repo: https://example.invalid/derivcheck
#     rev: v0.1.0
#     hooks:
#       - id: derivcheck-verify
#
# `language: system` runs the derivcheck on PATH (the .deb, or
# `cmake --install`); pre-commit passes the changed derivation files.
- id: derivcheck-verify
  name: derivcheck verify
  description: Check every claim of the changed derivation files exactly (exit 1 when one is refuted or unproved, 65 when one cannot be read).
  entry: derivcheck verify
  language: system
  files: ^derivations/.*\.toml$
  types: [toml]
