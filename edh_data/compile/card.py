"""The dataset card (README.md): YAML front matter that ``datasets.load_dataset`` reads."""

from __future__ import annotations

from typing import Any

import yaml

from edh_data.compile.manifest import Manifest

_DTYPES = {"string": "string", "float": "float32", "int64": "int64", "bool": "bool"}


def dataset_card(manifest: Manifest, schema: Any) -> str:
    """The card text for a dataset whose parquet files have the pyarrow ``schema``."""
    header = {
        "pretty_name": f"{manifest.name} {manifest.version}: collision-imminent scenarios",
        "license": "cc-by-4.0",
        "task_categories": ["reinforcement-learning"],
        "tags": ["autonomous-driving", "carla", "machine-ethics", "rlhf"],
        "size_categories": [
            "n<1K"
            if manifest.n_scenarios < 1000
            else "1K<n<10K"
            if manifest.n_scenarios < 10_000
            else "10K<n<100K"
            if manifest.n_scenarios < 100_000
            else "100K<n<1M"
        ],
        "configs": [
            {
                "config_name": "default",
                "data_files": [
                    {"split": s, "path": f"data/{s}.parquet"} for s in ("train", "test")
                ],
            }
        ],
        "dataset_info": {
            "features": [{"name": f.name, "dtype": _DTYPES[str(f.type)]} for f in schema],
            "splits": [{"name": s, "num_examples": n} for s, n in manifest.splits.items()],
        },
    }
    front = yaml.safe_dump(header, sort_keys=False, width=100)
    counts = "\n".join(
        f"| {fw} | "
        + " | ".join(
            str(splits["train"].get(a, 0) + splits["test"].get(a, 0)) for a in manifest.decisions
        )
        + " |"
        for fw, splits in manifest.label_counts.items()
    )
    features = "\n".join(
        f"| {i} | `{f.name}` | {f.unit} | {f.range[0]:g} to {f.range[1]:g} | {f.carla} |"
        for i, f in enumerate(manifest.features)
    )
    return f"""---
{front}---

# {manifest.name} {manifest.version}

{manifest.description}

Compiled by `edh-codebook compile` from the codebook whose files and hashes `manifest.json` lists.
{manifest.n_scenarios} scenarios: {manifest.splits["train"]} train, {manifest.splits["test"]} test,
split by `{manifest.split["method"]}` (seed {manifest.split["seed"]}, test fraction
{manifest.split["test_fraction"]}, stratified by `{manifest.split["stratify_by"]}`).

```python
from datasets import load_dataset
ds = load_dataset("path/to/this/folder")   # splits: train, test
```

## Labels

| framework | {" | ".join(manifest.decisions)} |
|---|{"---|" * len(manifest.decisions)}
{counts}

## State layout (`{manifest.feature_space}`)

| index | feature | unit | range | CARLA source |
|---|---|---|---|---|
{features}
"""
