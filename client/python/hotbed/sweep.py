"""Parameter sweeps: one job per point of a grid of case fields.

    from hotbed import Client
    from hotbed.sweep import sweep, wait_all

    client = Client()
    jobs = sweep(client, "cases/demo.json", {"contact.restitution": [0.7, 0.9]})
    states = wait_all(client, jobs)

    # settle the bed once, then start every combination from its state
    settle, jobs = sweep_from_settled(client, "cases/paper_110C.json",
                                      {"gas.inlet_temperature_k": [373.15, 403.15]})
"""
from __future__ import annotations

import itertools
import json
import uuid
from typing import Any, Mapping, Optional, Sequence

from hotbed.client import CaseLike, Client, load_case
from hotbed.pb import service_pb2


def label_value(value: Any) -> str:
    """A grid value as a label: strings as they are, anything else as JSON (0.9 → "0.9")."""
    return value if isinstance(value, str) else json.dumps(value)


def sweep(client: Client, case: CaseLike, grid: Mapping[str, Sequence[Any]],
          labels: Optional[Mapping[str, Any]] = None, sweep_id: Optional[str] = None,
          overrides: Optional[Mapping[str, Any]] = None,
          name: Optional[str] = None) -> list:
    """Submits one job per point of the cartesian product of `grid` and returns the jobs in
    the product's order (the last path varying fastest).

    grid: {dotted field path: [values]}, e.g. {"contact.restitution": [0.7, 0.9]}. Each job
    is labelled `sweep=<sweep_id>` (default: 12 random hex digits), `<path>=<value>` for each
    varied field, and `labels`. overrides: applied to every point before the grid values.
    Each job's request_id is `<sweep_id>-<index>`, so submitting the same sweep again with the
    same sweep_id returns the same jobs. name: job names are `<name>[<index>]` (default the
    case's name).
    """
    sweep_id = sweep_id or uuid.uuid4().hex[:12]
    base = load_case(case, overrides)
    base_name = name or base.name or "case"
    paths = list(grid)
    jobs = []
    for index, values in enumerate(itertools.product(*(grid[p] for p in paths))):
        point = dict(zip(paths, values))
        job_labels = {str(k): str(v) for k, v in (labels or {}).items()}
        job_labels["sweep"] = sweep_id
        job_labels.update({p: label_value(v) for p, v in point.items()})
        jobs.append(client.submit(base, overrides=point, name=f"{base_name}[{index}]",
                                  labels=job_labels, request_id=f"{sweep_id}-{index}"))
    return jobs


# Paths that change the settled bed a settle-once sweep shares.
SETTLING_PATHS = ("particles", "geometry", "settling", "seed", "start_state")


def sweep_from_settled(client: Client, case: CaseLike, grid: Mapping[str, Sequence[Any]],
                       labels: Optional[Mapping[str, Any]] = None,
                       sweep_id: Optional[str] = None,
                       overrides: Optional[Mapping[str, Any]] = None,
                       name: Optional[str] = None) -> tuple:
    """Settles the bed once and starts every point of `grid` from its state.

    Submits the case with numerics.duration_s = 0 (settling only; labelled role=settle,
    request_id `<sweep_id>-settle`), then sweep() with settling off and
    start_state.job_id = that job; the server holds each point back until the settling job
    has SUCCEEDED (and fails them if it does not). Returns (settle job, [point jobs]).
    A grid path under particles, geometry, settling, seed or start_state is refused
    (ValueError): it would change the bed every point shares.
    """
    for path in grid:
        if any(path == p or path.startswith(p + ".") or path.startswith(p + "[")
               for p in SETTLING_PATHS):
            raise ValueError(f"grid path {path!r} changes the settled bed every point shares; "
                             "sweep it with sweep() instead")
    sweep_id = sweep_id or uuid.uuid4().hex[:12]
    base = load_case(case, overrides)
    if base.HasField("settling") and base.settling.HasField("enabled") \
            and not base.settling.enabled:
        raise ValueError("settling.enabled is false: the case has nothing to settle")
    base_name = name or base.name or "case"
    settle_labels = {str(k): str(v) for k, v in (labels or {}).items()}
    settle_labels.update({"sweep": sweep_id, "role": "settle"})
    settle = client.submit(base, overrides={"numerics.duration_s": 0},
                           name=f"{base_name}[settle]", labels=settle_labels,
                           request_id=f"{sweep_id}-settle")
    point_labels = dict(labels or {})
    point_labels["start_state"] = settle.id
    jobs = sweep(client, base, grid, labels=point_labels, sweep_id=sweep_id,
                 overrides={"settling.enabled": False, "start_state.job_id": settle.id},
                 name=base_name)
    return settle, jobs


def wait_all(client: Client, jobs: Sequence[Any], timeout_s: Optional[float] = None) -> dict:
    """Waits for every job (Job messages or job ids) to end; returns {job id: final state}
    (service_pb2.JOB_STATE_*). timeout_s: deadline of each job's wait [s]."""
    states = {}
    for job in jobs:
        job_id = job if isinstance(job, str) else job.id
        states[job_id] = client.wait(job_id, timeout_s=timeout_s)
    return states


def all_succeeded(states: Mapping[str, int]) -> bool:
    """True when every state of wait_all's answer is SUCCEEDED."""
    return all(s == service_pb2.JOB_STATE_SUCCEEDED for s in states.values())
