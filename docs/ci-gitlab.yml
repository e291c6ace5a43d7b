# GitLab CI: verify the derivations of a repository; the JUnit report shows
# each step as a test case in merge requests. Copy into .gitlab-ci.yml.
# tests/install_ci_examples_test.py runs its derivcheck commands (the install
# needs the network).
derivations:
  image: debian:12
  variables:
    DERIVCHECK_DEB_URL: https://example.invalid/derivcheck/releases/derivcheck_0.1.0_amd64.deb
  before_script:
    - apt-get update
    - apt-get install -y --no-install-recommends ca-certificates curl
    - curl -fsSLo /tmp/derivcheck.deb "$DERIVCHECK_DEB_URL"
    - apt-get install -y --no-install-recommends /tmp/derivcheck.deb
  script:
    - derivcheck --version
    - derivcheck verify --format junit derivations > derivcheck-junit.xml
  artifacts:
    when: always
    reports:
      junit: derivcheck-junit.xml
