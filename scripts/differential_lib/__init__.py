"""The parts of scripts/differential: expression, oracle, generators."""
