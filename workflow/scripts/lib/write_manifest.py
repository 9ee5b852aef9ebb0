"""results/manifest.json: every variant (docs/CONTRACT.md), in config order."""

from solver.io import write_json


def main(inputs, outputs, params):
    """params.manifest: the plan's variant records."""
    write_json(outputs[0], params.manifest, indent=1)
    return f"{len(params.manifest)} variants"
