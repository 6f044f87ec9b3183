# SPDX-License-Identifier: GPL-3.0-or-later
"""An evaluation's reports: ``metrics.csv``, ``report.md`` and ``report.html``.

Everything is computed from the ledger (one entry per finished run), so a resumed evaluation
reports exactly what one uninterrupted run would. Table rows: one per configuration, one more
``<config> (before MCMC)`` for configurations with MCMC (the same runs' selected candidates,
i.e. what those runs return without MCMC) and ``oracle`` when ground-truth programs were given.
Columns: the evaluation metrics under the names of what ran, program correctness (k/n averaged
over images) and the mean job wall time per image.
"""

from __future__ import annotations

import csv
import html
import io
import statistics
from pathlib import Path
from typing import Any

from matfarm.jobs.batch import Item, Ledger
from matfarm.jobs.outputs import CANDIDATES, candidate_name

HIGHER_IS_BETTER = {"clip"}
BEFORE = " (before MCMC)"


def metric_columns(spec: Any, entries: list[dict[str, Any]]) -> list[str]:
    """The metric names that ran, in the spec's order (``swd`` -> ``swd-pyramid``...)."""
    seen = {name for e in entries for name in e.get("scores", {})}
    out = []
    for alias in spec.metrics:
        out += sorted(n for n in seen if (n == alias or n.startswith(alias + "-"))
                      and n not in out)
    return out + sorted(seen - set(out))


def _missing(spec: Any, columns: list[str], scoring: Any = None) -> dict[str, str]:
    from matfarm.scoring import ScoringConfig, availability

    cfg = scoring or ScoringConfig()
    out = {}
    for alias in spec.metrics:
        if not any(c == alias or c.startswith(alias + "-") for c in columns):
            found = availability(alias, cfg)
            out[alias] = found.reason or "no run produced a value"
    return out


def _mean(values: list[float]) -> float | None:
    return statistics.fmean(values) if values else None


def table_rows(spec: Any, entries: list[dict[str, Any]], failed: list[dict[str, Any]],
               columns: list[str]) -> list[dict[str, Any]]:
    """One dict per table row: method, metric means, correctness, time, image counts."""
    rows = []
    for cfg in spec.configs:
        runs = [e for e in entries if e["config"] == cfg.name]
        bad = sum(1 for f in failed if f["item"].split("/", 1)[0] == cfg.name)
        rows.append(_row(cfg.name, runs, bad, columns, "scores", "time_s"))
        if cfg.spec.mcmc_iters:
            rows.append(_row(cfg.name + BEFORE, runs, bad, columns, "scores_before_mcmc",
                             "time_before"))
    oracle = [e for e in entries if e["config"] == "oracle"]
    if oracle or any(f["item"].startswith("oracle/") for f in failed):
        bad = sum(1 for f in failed if f["item"].startswith("oracle/"))
        rows.append(_row("oracle", oracle, bad, columns, "scores", "time_s"))
    return rows


def _row(method: str, runs: list[dict[str, Any]], failed: int, columns: list[str],
         key: str, time_key: str) -> dict[str, Any]:
    valid = [e for e in runs if e.get("valid")]  # runs that returned a material
    row: dict[str, Any] = {"method": method, "images": len(runs), "with_result": len(valid),
                           "failed": failed}
    for col in columns:
        row[col] = _mean([e[key][col] for e in valid if col in e.get(key, {})])
    row["correctness"] = _mean([e["correctness"] for e in runs])
    times = [e["time_s"] - e.get("time_mcmc_s", 0.0) if time_key == "time_before"
             else e["time_s"] for e in runs]
    row["time_s"] = _mean(times)
    return row


def _fmt(value: float | None, digits: int = 4) -> str:
    return "n/a" if value is None else f"{value:.{digits}g}"


def write_reports(out: Path, spec: Any, items: list[Item], ledger: Ledger,
                  summary: dict[str, Any], scoring: Any = None) -> None:
    """Write ``metrics.csv``, ``report.md`` and ``report.html`` into ``out``; ``scoring``
    (a ``ScoringConfig``; ``None``: the defaults) says why a metric is not available."""
    ids = {it.id for it in items}
    entries = [e for e in ledger.done().values() if e["id"] in ids]
    failed = [f for f in ledger.failed().values() if f["item"].split("/", 1)[-1] in ids]
    columns = metric_columns(spec, entries)
    missing = _missing(spec, columns, scoring)
    rows = table_rows(spec, entries, failed, columns)
    (out / "metrics.csv").write_text(_csv(entries, failed, columns), encoding="utf-8")
    (out / "report.md").write_text(_markdown(spec, rows, columns, missing, failed, summary,
                                             entries), encoding="utf-8")
    (out / "report.html").write_text(_html(spec, items, entries, columns, rows, missing),
                                     encoding="utf-8")


CSV_FIELDS = ["config", "id", "state", "error", "tags", "n", "k", "correctness", "metric",
              "selected", "selected_loss", "best_loss", "improvement", "best_origin", "mcmc",
              "time_s", "time_mcmc_s"]


def _csv(entries: list[dict[str, Any]], failed: list[dict[str, Any]],
         columns: list[str]) -> str:
    buf = io.StringIO()
    fields = CSV_FIELDS + columns + [f"{c} before MCMC" for c in columns]
    writer = csv.DictWriter(buf, fieldnames=fields, extrasaction="ignore")
    writer.writeheader()
    for e in sorted(entries, key=lambda e: (e["config"], e["id"])):
        row = {**e, "state": "done", "tags": " ".join(e.get("tags", []))}
        row.update({c: e.get("scores", {}).get(c) for c in columns})
        row.update({f"{c} before MCMC": e.get("scores_before_mcmc", {}).get(c)
                    for c in columns})
        writer.writerow(row)
    for f in sorted(failed, key=lambda f: f["item"]):
        config, _, item = f["item"].partition("/")
        writer.writerow({"config": config, "id": item, "state": "failed",
                         "error": f["error"]})
    return buf.getvalue()


def _header(col: str) -> str:
    arrow = "↑" if col.split("-")[0] in HIGHER_IS_BETTER else "↓"
    return f"{col} {arrow}"


def _markdown(spec: Any, rows: list[dict[str, Any]], columns: list[str],
              missing: dict[str, str], failed: list[dict[str, Any]],
              summary: dict[str, Any], entries: list[dict[str, Any]]) -> str:
    heads = ["Method", *(_header(c) for c in columns), "correctness ↑", "time / image (s)",
             "images"]
    lines = ["# matfarm evaluation", "",
             f"{summary['items']} images, {len(spec.configs)} configuration(s); "
             f"{summary['workers']} render workers, {summary['parallel']} runs at once; "
             f"this session {summary['wall_s']:.0f} s wall "
             f"({summary['resumed']} runs taken from an earlier session).", "",
             "| " + " | ".join(heads) + " |", "|" + "---|" * len(heads)]
    for r in rows:
        images = f"{r['with_result']}/{r['images'] + r['failed']}"
        if r["failed"]:
            images += f" ({r['failed']} failed)"
        cells = [r["method"], *(_fmt(r[c]) for c in columns), _fmt(r["correctness"], 3),
                 _fmt(r["time_s"], 3), images]
        lines.append("| " + " | ".join(cells) + " |")
    selection = sorted({e["metric"] for e in entries if e.get("metric")})
    lines += ["", "Metric values are means over the images with a result; correctness is k/n"
              " per image, averaged; time is each run's wall time (runs share the farm).",
              f"Candidates were selected (and MCMC refined) with: {', '.join(selection) or '-'}."]
    if any(r["method"].endswith(BEFORE) for r in rows):
        lines.append("\"before MCMC\" rows are the same runs' selected candidates, which is what"
                     " those runs return without MCMC.")
    if missing:
        lines += ["", "Not reported (cannot run here):"]
        lines += [f"- {m}: {why}" for m, why in missing.items()]
    lines += ["", "## Configurations", ""]
    for c in spec.configs:
        s = c.spec
        lines.append(f"- **{c.name}**: sampler {s.sampler}{f' ({s.model})' if s.model else ''},"
                     f" N={s.n}, K={s.k}, MCMC {s.mcmc_iters} full renders ({s.mcmc_scheme},"
                     f" C={s.mcmc_chains}, B={s.mcmc_batch}), metric {s.metric},"
                     f" preset {s.preset}, seed {s.seed}")
    if failed:
        lines += ["", "## Failures", ""]
        lines += [f"- {f['item']}: {f['error']}" for f in sorted(failed, key=lambda f: f["item"])]
    return "\n".join(lines) + "\n"


def _img(src: str, caption: str) -> str:
    return (f'<figure><img src="{html.escape(src)}" loading="lazy" alt="">'
            f"<figcaption>{html.escape(caption)}</figcaption></figure>")


def _html(spec: Any, items: list[Item], entries: list[dict[str, Any]], columns: list[str],
          rows: list[dict[str, Any]], missing: dict[str, str]) -> str:
    by = {(e["config"], e["id"]): e for e in entries}
    main = columns[0] if columns else None
    parts = ["<!doctype html><meta charset=utf-8><title>matfarm evaluation</title>",
             "<style>body{font-family:sans-serif;margin:1em}figure{display:inline-block;"
             "margin:4px;text-align:center;font-size:12px}img{width:160px;height:160px}"
             "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 6px}"
             "section{border-top:1px solid #999;margin-top:1em}</style>",
             "<h1>matfarm evaluation</h1>", _html_table(rows, columns)]
    if missing:
        parts.append("<p>Not reported: " + html.escape("; ".join(
            f"{m} ({why})" for m, why in missing.items())) + "</p>")
    for it in items:
        parts.append(f"<section><h2>{html.escape(it.id)}</h2>")
        first = next((by[(c.name, it.id)] for c in spec.configs if (c.name, it.id) in by),
                     None)
        if first is not None:
            parts.append(_img(f"runs/{first['config']}/{it.id}/input.jpg", "input"))
        for c in spec.configs:
            parts.append(_html_run(by.get((c.name, it.id)), c.name, it.id, main))
        oracle = by.get(("oracle", it.id))
        if oracle is not None and oracle.get("valid"):
            parts.append(_img(f"runs/oracle/{it.id}/render.jpg",
                              f"oracle {main or ''} {_fmt(oracle['scores'].get(main))}"))
        parts.append("</section>")
    return "\n".join(parts) + "\n"


def _html_table(rows: list[dict[str, Any]], columns: list[str]) -> str:
    head = "".join(f"<th>{html.escape(_header(c))}</th>" for c in columns)
    out = [f"<table><tr><th>Method</th>{head}<th>correctness</th><th>time / image (s)</th>"
           "<th>images</th></tr>"]
    for r in rows:
        cells = "".join(f"<td>{_fmt(r[c])}</td>" for c in columns)
        out.append(f"<tr><td>{html.escape(r['method'])}</td>{cells}"
                   f"<td>{_fmt(r['correctness'], 3)}</td><td>{_fmt(r['time_s'], 3)}</td>"
                   f"<td>{r['with_result']}/{r['images'] + r['failed']}</td></tr>")
    return "".join(out) + "</table>"


def _html_run(entry: dict[str, Any] | None, config: str, item: str, main: str | None) -> str:
    if entry is None:
        return f"<p>{html.escape(config)}: no result</p>"
    if not entry.get("valid"):
        return f"<p>{html.escape(config)}: no valid candidate (k={entry['k']}/{entry['n']})</p>"
    base = f"runs/{config}/{item}"
    figs = [_img(f"{base}/best.jpg", f"{config} best: {entry['metric']} "
                 f"{_fmt(entry['best_loss'])} ({entry['best_origin']})")]
    if entry.get("mcmc"):
        figs.append(_img(f"{base}/{CANDIDATES}/{candidate_name(entry['selected'], '.jpg')}",
                         f"before MCMC: {_fmt(entry['selected_loss'])}"))
    figs += [_img(f"{base}/{CANDIDATES}/{candidate_name(index, '.jpg')}", f"#{index}: {_fmt(loss)}")
             for index, loss in entry.get("top", [])]
    return f"<div><h3>{html.escape(config)}</h3>{''.join(figs)}</div>"
