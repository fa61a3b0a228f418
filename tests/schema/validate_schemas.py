#!/usr/bin/env python3
"""Validates every shipped scene and pipeline against scenes/schema/ with a real JSON Schema
validator (python3-jsonschema), and checks that the loader and the schema agree on a corpus of
good and bad scene files (tests/data/schema-corpus: good-*.json load, bad-*.json are refused;
`eclat check` is the loader's verdict). Exit 77 (ctest skip) when jsonschema is not installed."""
import json
import pathlib
import subprocess
import sys

try:
    import jsonschema
except ImportError:
    print("python3-jsonschema is not installed (scripts/install-deps.sh): skipped")
    sys.exit(77)

eclat, root = sys.argv[1], pathlib.Path(sys.argv[2])
schemas = root / "scenes" / "schema"
scene_validator = jsonschema.Draft202012Validator(json.loads((schemas / "scene.schema.json").read_text()))
pipeline_validator = jsonschema.Draft202012Validator(json.loads((schemas / "pipeline.schema.json").read_text()))
jsonschema.Draft202012Validator.check_schema(scene_validator.schema)
jsonschema.Draft202012Validator.check_schema(pipeline_validator.schema)

failures = 0
checked = 0


def problems(validator, path):
    return [f"{'/' + '/'.join(map(str, e.absolute_path))}: {e.message}" for e in validator.iter_errors(json.loads(path.read_text()))]


shipped = [p for p in sorted((root / "scenes").rglob("*.json")) if schemas not in p.parents]
shipped += sorted((root / "tests" / "data" / "compose").glob("*.json"))
for path in shipped:
    is_pipeline = (root / "scenes" / "pipelines") in path.parents
    found = problems(pipeline_validator if is_pipeline else scene_validator, path)
    if path.name.startswith(("multi-error", "cycle-")):
        continue  # loader-broken on purpose, schema-valid or not
    checked += 1
    if found:
        failures += 1
        print(f"FAIL {path.relative_to(root)}: {found}")

# The corpus: the schema's verdict equals the loader's.
for path in sorted((root / "tests" / "data" / "schema-corpus").glob("*.json")):
    schema_ok = not problems(scene_validator, path)
    loader = subprocess.run([eclat, "check", str(path)], capture_output=True, text=True)
    loader_ok = loader.returncode == 0
    want_ok = path.name.startswith("good-")
    checked += 1
    if schema_ok != want_ok or loader_ok != want_ok:
        failures += 1
        print(f"FAIL {path.name}: schema {'accepts' if schema_ok else 'refuses'}, loader {'accepts' if loader_ok else 'refuses'}"
              f" ({loader.stderr.strip()}), want {'accept' if want_ok else 'refuse'}")

print(f"{checked} files checked, {failures} failed")
sys.exit(1 if failures else 0)
