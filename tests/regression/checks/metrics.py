"""Figures of a check for bin/validate's report: merged into a JSON object in a file."""
import json
import os


def save(path, **values):
    """Adds `values` to the JSON object in `path` (created if missing); nothing if path is None."""
    if not path:
        return
    data = {}
    if os.path.exists(path):
        with open(path) as f:
            data = json.load(f)
    data.update({k: (v.item() if hasattr(v, "item") else v) for k, v in values.items()})
    with open(path + ".tmp", "w") as f:
        json.dump(data, f, indent=1)
    os.replace(path + ".tmp", path)
