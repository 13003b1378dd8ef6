#!/usr/bin/env python3
"""The JSON Schema of the spec format (specs/scriptmotion.schema.json) is a valid draft 2020-12
schema, accepts every example spec and rejects the corpus files whose error is one of type or
shape (the other errors, such as a cusp or a decreasing knot, are beyond what a schema says).

Usage: check_schema.py SOURCE_DIR
"""
import json
import sys
from pathlib import Path

import yaml
from jsonschema import Draft202012Validator

# specs/invalid files the schema must reject. Left out, because a schema cannot see them:
# version_float (JSON Schema counts 1.0 as the integer 1), boolean_yes (PyYAML reads YAML 1.1,
# where yes is true), duplicate_key (lost in loading), number_nan, number_overflow, and every
# rule about values (cusps, knots, monotonicity, ranges).
TYPE_ERRORS = [
    "version_missing", "version_string", "version_two", "unknown_top_key", "unknown_nested_key",
    "number_quoted", "point_wrong_length", "degree_one", "degree_unsupported", "duration_zero",
    "duration_missing", "distance_with_constant_speed", "two_timing_forms", "timing_missing",
    "keys_with_path", "rotation_wrong_length", "not_a_mapping", "repeat_zero", "parameterization_with_path",
    "units_length_unknown", "units_time_key",
]


def main():
    root = Path(sys.argv[1])
    schema = json.loads((root / "specs" / "scriptmotion.schema.json").read_text())
    Draft202012Validator.check_schema(schema)
    validator = Draft202012Validator(schema)
    failures = 0
    examples = sorted((root / "specs" / "examples").glob("*.yaml"))
    for spec in examples:
        errors = list(validator.iter_errors(yaml.safe_load(spec.read_text())))
        if errors:
            failures += 1
            print(f"FAIL {spec.name}: rejected by the schema: {errors[0].message}")
    for name in TYPE_ERRORS:
        spec = root / "specs" / "invalid" / f"{name}.yaml"
        if validator.is_valid(yaml.safe_load(spec.read_text())):
            failures += 1
            print(f"FAIL invalid/{spec.name}: accepted by the schema")
    print(f"schema: {len(examples)} examples accepted, {len(TYPE_ERRORS)} invalid specs rejected, {failures} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
