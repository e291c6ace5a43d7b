# GitHub Actions: verify the derivations of a repository on every push and
# pull request; failing claims become annotations on the changed lines and
# results in the code-scanning tab (SARIF). Copy to
# .github/workflows/derivations.yml. tests/install_ci_examples_test.py runs
# its derivcheck commands (the install step needs the network).
name: derivations
on: [push, pull_request]

jobs:
  verify:
    runs-on: ubuntu-latest
    container: debian:12
    permissions:
      contents: read
      security-events: write   # upload-sarif
    steps:
      - uses: actions/checkout@v4
      - name: Install derivcheck
        # The .deb of a release (`cpack -G DEB` in a build of derivcheck);
        # apt resolves its Depends.
        run: |
          apt-get update
          apt-get install -y --no-install-recommends ca-certificates curl
          curl -fsSLo /tmp/derivcheck.deb "$DERIVCHECK_DEB_URL"
          apt-get install -y --no-install-recommends /tmp/derivcheck.deb
        env:
          DERIVCHECK_DEB_URL: https://example.invalid/derivcheck/releases/derivcheck_0.1.0_amd64.deb
      - name: Verify (annotations)
        run: derivcheck verify --format github derivations
      - name: Verify (SARIF)
        if: always()
        # Exit 1 (a claim refuted or unproved) still uploads; 65 and 70 fail.
        run: derivcheck verify --format sarif derivations > derivcheck.sarif || [ $? -eq 1 ]
      - uses: github/codeql-action/upload-sarif@v3
        if: always()
        with:
          sarif_file: derivcheck.sarif
          category: derivcheck
