# SPDX-License-Identifier: GPL-3.0-or-later
"""Static checks of infra/ (Dockerfiles, KubeRay and Kubernetes manifests, Prometheus, Grafana).

Nothing here builds an image or talks to a cluster: the manifests are parsed and the fields
matfarm relies on are compared with the code they must agree with (resource names, settings,
metric names, interpreter paths, versions).
"""

from __future__ import annotations

import ast
import fnmatch
import json
import re
import shlex
import tomllib
from pathlib import Path

import pytest
import yaml

from matfarm.cluster import resources

ROOT = Path(__file__).resolve().parents[2]
INFRA = ROOT / "infra"
K8S = INFRA / "k8s"
DOCKER = INFRA / "docker"
DEPLOY_DOC = ROOT / "docs" / "deploy.md"
DOCKERFILES = {role: DOCKER / f"{role}.Dockerfile" for role in ("render-worker", "sampler-gpu",
                                                                   "api")}
RAY_IMAGES = {"head": "matfarm/api", "render": "matfarm/render-worker",
              "sampler-gpu": "matfarm/sampler-gpu"}
CUSTOM = {resources.BLENDER_SLOT, resources.SAMPLER_GPU, resources.SCORER_SLOT}


def _docs(path: Path) -> list[dict]:
    return [d for d in yaml.safe_load_all(path.read_text()) if d is not None]


def _k8s(kind: str) -> list[dict]:
    return [d for path in sorted(K8S.glob("*.yaml")) for d in _docs(path) if d["kind"] == kind]


def _raycluster() -> dict:
    (rc,) = _k8s("RayCluster")
    return rc


def _groups() -> dict[str, dict]:
    """Head and worker groups of the RayCluster, by name (``head`` for the head)."""
    spec = _raycluster()["spec"]
    groups = {"head": spec["headGroupSpec"]}
    groups.update({g["groupName"]: g for g in spec["workerGroupSpecs"]})
    return groups


def _ray_resources(params: dict) -> dict[str, float]:
    """The custom resources of ``rayStartParams`` (KubeRay's quoted JSON string)."""
    raw = params.get("resources")
    if raw is None:
        return {}
    raw = raw.strip()
    if raw.startswith('"') and raw.endswith('"'):
        raw = raw[1:-1].replace('\\"', '"')
    return json.loads(raw)


def _pod_specs() -> list[tuple[str, dict]]:
    """(owner, pod spec) of every pod template in the manifests."""
    out = []
    for kind in ("Deployment", "StatefulSet"):
        out += [(f"{kind}/{d['metadata']['name']}", d["spec"]["template"]["spec"])
                for d in _k8s(kind)]
    out += [(f"RayCluster/{name}", g["template"]["spec"]) for name, g in _groups().items()]
    return out


def _env(container: dict) -> dict[str, str | None]:
    return {e["name"]: e.get("value") for e in container.get("env", [])}


def _instructions(path: Path) -> list[tuple[str, str]]:
    """(instruction, arguments) of a Dockerfile, continuations joined, comments dropped."""
    lines, buf = [], ""
    for line in path.read_text().splitlines():
        if not buf and (not line.strip() or line.lstrip().startswith("#")):
            continue
        if line.rstrip().endswith("\\"):
            buf += line.rstrip()[:-1] + " "
            continue
        buf += line
        word, _, rest = buf.strip().partition(" ")
        lines.append((word.upper(), rest.strip()))
        buf = ""
    return lines


def _args(path: Path) -> dict[str, str]:
    return dict(a.split("=", 1) for i, a in _instructions(path) if i == "ARG" and "=" in a)


def _apt_packages(command: str) -> set[str]:
    """Packages of every ``apt-get install`` in a shell command."""
    lexer = shlex.shlex(command, posix=True, punctuation_chars=True)
    lexer.whitespace_split = True
    found: set[str] = set()
    words: list[str] = []
    for token in [*lexer, ";"]:
        if token not in {"&&", "||", ";", "|", "&"}:
            words.append(token)
            continue
        if "apt-get" in words and "install" in words:
            found |= {w for w in words[words.index("install") + 1:] if not w.startswith("-")}
        words = []
    return found


def _setup_runtime_packages() -> set[str]:
    """The packages scripts/setup.sh installs for every machine (its first apt_install)."""
    text = (ROOT / "scripts" / "setup.sh").read_text().replace("\\\n", " ")
    calls = [line.split() for line in text.splitlines() if line.strip().startswith("apt_install ")]
    assert calls, "scripts/setup.sh has no apt_install call"
    return set(calls[0][1:])


# -- YAML and Kubernetes objects -----------------------------------------------------------------

def test_every_yaml_parses_and_every_object_is_named():
    files = sorted(INFRA.rglob("*.yaml")) + sorted(INFRA.rglob("*.yml"))
    assert len(files) >= 6, files
    for path in files:
        docs = _docs(path)
        assert docs, f"{path} is empty"
        if path.parent != K8S:
            continue
        for doc in docs:
            assert {"apiVersion", "kind"} <= doc.keys(), f"{path}: {doc}"
            if doc["kind"] != "Kustomization":
                assert doc["metadata"]["name"], f"{path}: {doc['kind']} without a name"


def test_kustomization_lists_every_manifest():
    (kust,) = _docs(K8S / "kustomization.yaml")
    listed = set(kust["resources"])
    present = {p.name for p in K8S.glob("*.yaml")} - {"kustomization.yaml"}
    assert listed == present, f"listed {sorted(listed)}, present {sorted(present)}"
    assert kust["namespace"]
    images = {i["name"] for i in kust.get("images", [])}
    assert set(RAY_IMAGES.values()) <= images


def test_raycluster_has_the_fields_kuberay_needs():
    rc = _raycluster()
    assert rc["apiVersion"] == "ray.io/v1"
    spec = rc["spec"]
    assert spec["enableInTreeAutoscaling"] is True
    auto = spec["autoscalerOptions"]
    assert auto["upscalingMode"] in {"Default", "Aggressive", "Conservative"}
    assert isinstance(auto["idleTimeoutSeconds"], int) and auto["idleTimeoutSeconds"] > 0
    assert spec["workerGroupSpecs"], "no worker groups"
    for name, group in _groups().items():
        params = group["rayStartParams"]
        assert all(isinstance(v, str) for v in params.values()), \
            f"{name}: KubeRay takes rayStartParams as strings: {params}"
        assert group["template"]["spec"]["containers"], f"{name} has no container"
        if name == "head":
            continue
        lo, n, hi = group["minReplicas"], group["replicas"], group["maxReplicas"]
        assert all(isinstance(v, int) for v in (lo, n, hi)), name
        assert 0 <= lo <= n <= hi and hi >= 1, f"{name}: min {lo}, replicas {n}, max {hi}"


def test_ray_groups_run_the_right_images():
    groups = _groups()
    assert set(groups) == set(RAY_IMAGES)
    for name, image in RAY_IMAGES.items():
        ray_container = groups[name]["template"]["spec"]["containers"][0]
        assert ray_container["image"].split(":")[0] == image, name


def test_custom_resources_are_the_ones_cluster_resources_names():
    groups = _groups()
    advertised = {name: _ray_resources(g["rayStartParams"]) for name, g in groups.items()}
    assert set().union(*advertised.values()) == CUSTOM, advertised
    render = advertised["render"]
    assert render.get(resources.BLENDER_SLOT, 0) >= 1
    assert render.get(resources.SCORER_SLOT, 0) >= 1
    # A render worker takes one slot and renders with THREADS_PER_WORKER cores.
    cpus = int(groups["render"]["rayStartParams"]["num-cpus"])
    assert cpus == render[resources.BLENDER_SLOT] * resources.THREADS_PER_WORKER
    assert "num-cpus" in groups["head"]["rayStartParams"], "the head would take render work"
    assert not advertised["head"].get(resources.BLENDER_SLOT), "the head image has no bpy"


def test_worker_plan_shares_the_cores_out_between_the_workers():
    assert resources.worker_plan(2) == (1, 2)
    assert resources.worker_plan(2, 2) == (2, 1)  # one render slot per core
    assert resources.worker_plan(16) == (4, 4)
    assert resources.worker_plan(16, 3) == (3, 5)
    assert resources.worker_plan(2, 4) == (4, 1)  # more workers than cores: one thread each


def test_gpu_sampler_replicas_go_to_the_sampler_gpu_nodes_where_there_are_some():
    from matfarm.jobs.models import ModelChoice
    from matfarm.samplers.registry import model_factory
    from matfarm.settings import load_settings

    env = load_settings({"MATFARM_VLLM_TP": "2"})
    cluster = {"GPU": 6.0, resources.SAMPLER_GPU: 4.0}  # 2 of the GPUs are render nodes'
    _, opts = model_factory(ModelChoice(sampler="vllm", model="m"), env, True, cluster)
    assert opts == {"num_gpus": 2, "resources": {resources.SAMPLER_GPU: 2}}
    _, opts = model_factory(ModelChoice(sampler="hf", model="m"), env, True, cluster)
    assert opts == {"num_gpus": 1, "resources": {resources.SAMPLER_GPU: 1}}
    # One machine (embedded Ray): no sampler slots advertised, any GPU will do.
    _, opts = model_factory(ModelChoice(sampler="vllm", model="m"), env, True, {"GPU": 1.0})
    assert opts == {"num_gpus": 2}


def test_sampler_group_asks_for_the_gpus_it_advertises():
    group = _groups()["sampler-gpu"]
    gpus = int(group["rayStartParams"]["num-gpus"])
    assert gpus >= 1
    assert _ray_resources(group["rayStartParams"]) == {resources.SAMPLER_GPU: gpus}
    container = group["template"]["spec"]["containers"][0]
    limits = container["resources"]["limits"]
    assert int(limits["nvidia.com/gpu"]) == gpus
    assert int(container["resources"]["requests"].get("nvidia.com/gpu", gpus)) == gpus


def test_ray_containers_run_workers_at_niceness_zero():
    for name, group in _groups().items():
        ray_container = group["template"]["spec"]["containers"][0]
        assert _env(ray_container).get("RAY_worker_niceness") == "0", name
    for role in ("render-worker", "sampler-gpu", "api"):
        envs = " ".join(a for i, a in _instructions(DOCKERFILES[role]) if i == "ENV")
        assert "RAY_worker_niceness=0" in envs.split(), role


def test_metrics_ports_and_the_prometheus_ray_job_agree():
    rc = _raycluster()
    for name, group in _groups().items():
        port = int(group["rayStartParams"]["metrics-export-port"])
        ports = {p.get("name"): p["containerPort"]
                 for p in group["template"]["spec"]["containers"][0].get("ports", [])}
        assert ports.get("metrics") == port, f"{name}: metrics port {port} not declared"
    prom = _docs(INFRA / "prometheus" / "prometheus.yml")[0]
    (ray_job,) = [j for j in prom["scrape_configs"] if j["job_name"] == "ray"]
    keeps = {r["source_labels"][0]: r["regex"] for r in ray_job["relabel_configs"]
             if r.get("action") == "keep"}
    assert keeps["__meta_kubernetes_pod_label_ray_io_cluster"] == rc["metadata"]["name"]
    assert keeps["__meta_kubernetes_pod_container_port_name"] == "metrics"


def test_prometheus_scrapes_the_api_service_with_a_token_file():
    prom = _docs(INFRA / "prometheus" / "prometheus.yml")[0]
    (api_job,) = [j for j in prom["scrape_configs"] if j["job_name"] == "matfarm-api"]
    assert api_job.get("metrics_path", "/metrics") == "/metrics"
    auth = api_job["authorization"]
    assert auth.get("type", "Bearer") == "Bearer" and auth["credentials_file"].startswith("/")
    (target,) = api_job["static_configs"][0]["targets"]
    host, port = target.rsplit(":", 1)
    (svc,) = [s for s in _k8s("Service") if s["metadata"]["name"] == "matfarm-api"]
    (kust,) = _docs(K8S / "kustomization.yaml")
    assert host in {svc["metadata"]["name"], f"{svc['metadata']['name']}.{kust['namespace']}.svc"}
    assert int(port) in {p["port"] for p in svc["spec"]["ports"]}


def test_pods_run_as_non_root():
    specs = _pod_specs()
    assert len(specs) >= 5
    for owner, spec in specs:
        ctx = spec.get("securityContext", {})
        assert ctx.get("runAsNonRoot") is True, owner
        assert ctx.get("runAsUser", 0) != 0, owner


def test_every_claim_and_secret_exists_or_is_documented():
    claims = {c["metadata"]["name"] for c in _k8s("PersistentVolumeClaim")}
    doc = DEPLOY_DOC.read_text()
    secrets = set()
    templates = {t["metadata"]["name"] for sts in _k8s("StatefulSet")
                 for t in sts["spec"].get("volumeClaimTemplates", [])}
    for owner, spec in _pod_specs():
        for vol in spec.get("volumes", []):
            if "persistentVolumeClaim" in vol:
                assert vol["persistentVolumeClaim"]["claimName"] in claims, owner
        mounted = {v["name"] for v in spec.get("volumes", [])} | templates
        for container in spec["containers"]:
            for mount in container.get("volumeMounts", []):
                assert mount["name"] in mounted, f"{owner}: {mount['name']} is not a volume"
            for env in container.get("env", []):
                ref = env.get("valueFrom", {}).get("secretKeyRef")
                if ref:
                    secrets.add(ref["name"])
    assert secrets, "no secret referenced (the Redis password should be one)"
    for name in secrets:
        assert name in doc, f"docs/deploy.md does not say how to create the Secret {name}"
    prom = (INFRA / "prometheus" / "prometheus.yml").read_text()
    token_secret = re.search(r"/etc/prometheus/secrets/([\w.-]+)/", prom).group(1)
    assert token_secret in doc


def test_redis_is_a_statefulset_with_aof_on_its_claim():
    (sts,) = _k8s("StatefulSet")
    (container,) = sts["spec"]["template"]["spec"]["containers"]
    args = container.get("command", []) + container.get("args", [])
    assert args[args.index("--appendonly") + 1] == "yes"
    data_dir = args[args.index("--dir") + 1]
    templates = {t["metadata"]["name"] for t in sts["spec"]["volumeClaimTemplates"]}
    mounts = {m["mountPath"]: m["name"] for m in container["volumeMounts"]}
    assert mounts.get(data_dir) in templates, f"--dir {data_dir} is not on a claim"
    assert "--requirepass" in args
    services = {s["metadata"]["name"] for s in _k8s("Service")}
    assert sts["spec"]["serviceName"] in services


def test_redis_url_points_at_the_redis_service():
    (sts,) = _k8s("StatefulSet")
    port = sts["spec"]["template"]["spec"]["containers"][0]["ports"][0]["containerPort"]
    urls = [_env(c)["MATFARM_REDIS_URL"] for _, spec in _pod_specs() for c in spec["containers"]
            if "MATFARM_REDIS_URL" in _env(c)]
    assert len(urls) >= 2, "the API and the runner both need MATFARM_REDIS_URL"
    for url in urls:
        host = re.match(r"redis://(?:[^@]*@)?([^:/]+):(\d+)", url)
        assert host and host.group(1) == sts["spec"]["serviceName"], url
        assert int(host.group(2)) == port, url


# -- settings ------------------------------------------------------------------------------------

def _settings_names() -> set[str]:
    """The MATFARM_* names matfarm/settings.py reads (string constants in its code)."""
    tree = ast.parse((ROOT / "matfarm" / "settings.py").read_text())
    (load,) = [n for n in tree.body if isinstance(n, ast.FunctionDef)
               and n.name == "load_settings"]
    return {n.value for n in ast.walk(load) if isinstance(n, ast.Constant)
            and isinstance(n.value, str) and n.value.startswith("MATFARM_")}


def test_settings_names_are_read_from_settings_py():
    names = _settings_names()
    assert {"MATFARM_REDIS_URL", "MATFARM_DATA_DIR", "MATFARM_RAY_ADDRESS"} <= names


def test_every_matfarm_variable_in_infra_exists_in_settings():
    known = _settings_names()
    files = [p for p in INFRA.rglob("*") if p.is_file()] + [DEPLOY_DOC, ROOT / ".dockerignore"]
    used: dict[str, str] = {}
    for path in files:
        for name in re.findall(r"\bMATFARM_[A-Z0-9_]+", path.read_text()):
            used.setdefault(name, path.relative_to(ROOT).as_posix())
    assert used, "no MATFARM_ variable found"
    unknown = {n: f for n, f in used.items() if n not in known}
    assert not unknown, f"not read by matfarm/settings.py: {unknown}"


def test_runner_settings_match_the_images():
    head = _groups()["head"]["template"]["spec"]["containers"]
    (runner,) = [c for c in head if c["name"] == "runner"]
    env = _env(runner)
    venv = [a for i, a in _instructions(DOCKERFILES["render-worker"]) if i == "ENV"
            and "VIRTUAL_ENV=" in a]
    assert venv, "the render image sets no VIRTUAL_ENV"
    venv_path = re.search(r"VIRTUAL_ENV=(\S+)", venv[0]).group(1)
    assert env["MATFARM_WORKER_PYTHON"] == f"{venv_path}/bin/python"
    for role in ("sampler-gpu", "api"):
        assert f"VIRTUAL_ENV={venv_path}" in DOCKERFILES[role].read_text(), role
    assert env["MATFARM_RAY_ADDRESS"].endswith(":6379"), "the runner must join the head's GCS"
    assert not env["MATFARM_RAY_ADDRESS"].startswith("ray://"), \
        "Ray Client cannot carry the samplers' streaming calls"
    mounts = {m["name"]: m["mountPath"] for m in runner["volumeMounts"]}
    ray_mounts = {m["name"]: m["mountPath"] for m in head[0]["volumeMounts"]}
    assert mounts.get("ray-logs") == ray_mounts.get("ray-logs") == "/tmp/ray"
    (api,) = [d for d in _k8s("Deployment") if d["metadata"]["name"] == "matfarm-api"]
    api_container = api["spec"]["template"]["spec"]["containers"][0]
    assert _env(api_container)["MATFARM_DATA_DIR"] == env["MATFARM_DATA_DIR"]
    api_mounts = {m["mountPath"] for m in api_container["volumeMounts"]}
    assert env["MATFARM_DATA_DIR"] in api_mounts and env["MATFARM_DATA_DIR"] in mounts.values()


# -- metrics -------------------------------------------------------------------------------------

PROMQL_WORDS = {"by", "without", "on", "ignoring", "group_left", "group_right", "bool", "and",
                "or", "unless", "offset", "inf", "nan"}


def _exported() -> set[str]:
    from matfarm.api.metrics import _prometheus

    state = {"queue_depth": {"high": 1, "normal": 2, "low": 0},
             "jobs_by_state": {"queued": 3, "running": 1, "done": 5}, "workers": 4,
             "utilisation": 0.5}
    text = _prometheus(state, {"renders": 7.0, "candidates": 9.0})
    return {re.match(r"[a-zA-Z_:][\w:]*", line).group(0) for line in text.splitlines()
            if line and not line.startswith("#")}


def _promql_metrics(expr: str) -> set[str]:
    """Metric names in a PromQL expression (no functions, labels, keywords or durations)."""
    expr = re.sub(r'"(?:[^"\\]|\\.)*"', "", expr)
    expr = re.sub(r"\{[^}]*\}", "", expr)
    expr = re.sub(r"\[[^\]]*\]", "", expr)
    expr = re.sub(r"\b(by|without|on|ignoring|group_left|group_right)\s*\([^)]*\)", "", expr)
    names = set()
    for m in re.finditer(r"[a-zA-Z_:][\w:]*", expr):
        rest = expr[m.end():].lstrip()
        if rest.startswith("(") or m.group(0).lower() in PROMQL_WORDS:
            continue
        names.add(m.group(0))
    return names


def _dashboard_exprs() -> list[str]:
    dash = json.loads((INFRA / "grafana" / "matfarm-dashboard.json").read_text())
    return [t["expr"] for p in dash["panels"] for t in p.get("targets", [])]


def test_promql_metric_extraction():
    got = _promql_metrics('histogram_quantile(0.9, sum by (le) (rate(a_bucket{x="y"}[5m])))'
                          " / on (job) b_total")
    assert got == {"a_bucket", "b_total"}


def test_dashboard_parses_and_panels_are_well_formed():
    dash = json.loads((INFRA / "grafana" / "matfarm-dashboard.json").read_text())
    assert dash["title"] and dash["uid"] and isinstance(dash["schemaVersion"], int)
    ids = [p["id"] for p in dash["panels"]]
    assert len(ids) == len(set(ids)), "panel ids repeat"
    for panel in dash["panels"]:
        assert {"x", "y", "w", "h"} <= panel["gridPos"].keys(), panel["title"]
        assert panel["targets"] and all(t["expr"].strip() for t in panel["targets"])
        refs = [t["refId"] for t in panel["targets"]]
        assert len(refs) == len(set(refs)), panel["title"]


def test_dashboard_uses_only_metrics_the_api_exports():
    exported = _exported()
    assert {"matfarm_queue_depth", "matfarm_render_seconds_bucket"} <= exported
    used = set().union(*(_promql_metrics(e) for e in _dashboard_exprs()))
    assert used and used <= exported, f"not exported by /metrics: {sorted(used - exported)}"
    prom = (INFRA / "prometheus" / "prometheus.yml").read_text()
    named = set(re.findall(r"\bmatfarm_\w+", prom))
    assert named <= exported, f"not exported by /metrics: {sorted(named - exported)}"


def test_dashboard_covers_the_farm():
    exprs = _dashboard_exprs()
    used = set().union(*(_promql_metrics(e) for e in exprs))
    for name in ("matfarm_queue_depth", "matfarm_jobs", "matfarm_workers",
                 "matfarm_worker_utilisation", "matfarm_candidates_total",
                 "matfarm_renders_total", "matfarm_render_seconds_bucket"):
        assert name in used, f"no panel shows {name}"
    quantiles = [e for e in exprs if "histogram_quantile" in e
                 and "matfarm_render_seconds_bucket" in e and "by (le)" in e]
    assert len(quantiles) >= 2, "render latency needs quantiles of the histogram"
    for expr in exprs:
        for m in re.finditer(r"\bmatfarm_\w+_total\b", expr):
            assert re.search(r"\b(rate|irate|increase)\($", expr[:m.start()]), \
                f"counter {m.group(0)} shown raw in {expr!r}"


# -- Dockerfiles ---------------------------------------------------------------------------------

def _pyproject() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())


def _pin(name: str) -> str:
    for req in _pyproject()["project"]["dependencies"]:
        m = re.fullmatch(rf"{name}==(\S+)", req)
        if m:
            return m.group(1)
    raise AssertionError(f"pyproject.toml does not pin {name}")


def test_images_use_python_3_11():
    assert re.search(r"3\.11(?!\d)", _pyproject()["project"]["requires-python"])
    for role in ("render-worker", "api"):
        (base,) = [a for i, a in _instructions(DOCKERFILES[role]) if i == "FROM"]
        assert re.fullmatch(r"python:3\.11-slim(-\w+)?", base), f"{role}: {base}"
    sampler = DOCKERFILES["sampler-gpu"]
    assert _args(sampler)["PYTHON_VERSION"] == "3.11"
    runs = " ".join(a for i, a in _instructions(sampler) if i == "RUN")
    assert "python${PYTHON_VERSION}-venv" in runs and "python${PYTHON_VERSION} -m venv" in runs
    (base,) = [a for i, a in _instructions(sampler) if i == "FROM"]
    assert base == "${CUDA_IMAGE}" and _args(sampler)["CUDA_IMAGE"].startswith("nvidia/cuda:")


def test_render_image_pins_bpy_as_pyproject_does():
    assert _pin("bpy") == "5.0.1"
    path = DOCKERFILES["render-worker"]
    assert _args(path)["BPY_VERSION"] == _pin("bpy")
    runs = " ".join(a for i, a in _instructions(path) if i == "RUN")
    assert '"bpy==${BPY_VERSION}"' in runs
    for role in ("api", "sampler-gpu"):
        runs = " ".join(a for i, a in _instructions(DOCKERFILES[role]) if i == "RUN")
        assert "--without bpy" in runs and "--no-deps /src" in runs, role
        assert "bpy==" not in runs, role


def test_render_image_installs_the_libraries_setup_sh_installs_for_bpy():
    wanted = _setup_runtime_packages() - {"redis-server"}
    assert {"libxrender1", "libgl1", "libegl1"} <= wanted
    runs = " && ".join(a for i, a in _instructions(DOCKERFILES["render-worker"]) if i == "RUN")
    missing = wanted - _apt_packages(runs)
    assert not missing, f"render-worker.Dockerfile lacks {sorted(missing)}"


def test_ray_images_have_wget_for_kuberay_probes_and_one_ray_version():
    versions = set()
    for role, path in DOCKERFILES.items():
        runs = " && ".join(a for i, a in _instructions(path) if i == "RUN")
        assert "wget" in _apt_packages(runs), role
        assert '"ray[default]==${RAY_VERSION}"' in runs, role
        versions.add(_args(path)["RAY_VERSION"])
    assert versions == {_raycluster()["spec"]["rayVersion"]}
    (ray_req,) = [r for r in _pyproject()["project"]["dependencies"] if r.startswith("ray")]
    floor = tuple(int(x) for x in re.search(r">=([\d.]+)", ray_req).group(1).split("."))
    assert tuple(int(x) for x in versions.pop().split(".")) >= floor


def test_sampler_image_installs_the_vllm_extra():
    assert "vllm" in _pyproject()["project"]["optional-dependencies"]
    runs = " ".join(a for i, a in _instructions(DOCKERFILES["sampler-gpu"]) if i == "RUN")
    assert "--extra vllm" in runs


def test_images_run_as_non_root():
    for role, path in DOCKERFILES.items():
        steps = _instructions(path)
        users = [n for n, (i, _) in enumerate(steps) if i == "USER"]
        assert users, f"{role} sets no USER"
        user = steps[users[-1]][1].split(":")[0]
        assert user not in {"root", "0"}, role
        assert not any(i == "RUN" for i, _ in steps[users[-1]:]), f"{role} runs as root last"
        assert re.search(rf"useradd\b.*\b{re.escape(user)}\b",
                         " ".join(a for i, a in steps if i == "RUN")), role


def test_node_entry_script_uses_the_resource_constants():
    text = (DOCKER / "ray-node.sh").read_text()
    code = re.search(r"<<'PY'\n(.*?)\nPY\n", text, re.S).group(1)
    tree = ast.parse(code)
    imported = {a.name for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)
                and n.module == "matfarm.cluster.resources" for a in n.names}
    assert imported == {"BLENDER_SLOT", "SAMPLER_GPU", "SCORER_SLOT"}
    assert all(hasattr(resources, name) for name in imported)
    assert not any(name in text for name in CUSTOM), "resource names spelled out, not imported"
    for role in ("render-worker", "sampler-gpu"):
        steps = _instructions(DOCKERFILES[role])
        (entry,) = [json.loads(a) for i, a in steps if i == "ENTRYPOINT"]
        assert any(i == "RUN" and f"ray-node.sh {entry[0]}" in a for i, a in steps), role


def test_requirements_helper_keeps_pins_and_drops_bpy():
    import importlib.util

    spec = importlib.util.spec_from_file_location("infra_requirements", DOCKER / "requirements.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    reqs = module.requirements(ROOT / "pyproject.toml", ["vllm"], ["bpy"])
    assert not any(r.startswith("bpy") for r in reqs)
    assert f"torch=={_pin('torch')}" in reqs and any(r.startswith("vllm") for r in reqs)
    assert any(r.startswith("bpy") for r in module.requirements(ROOT / "pyproject.toml", [], []))
    with pytest.raises(SystemExit):
        module.requirements(ROOT / "pyproject.toml", ["no-such-extra"], [])


def test_dockerignore_keeps_what_the_builds_copy():
    patterns = [line.strip() for line in (ROOT / ".dockerignore").read_text().splitlines()
                if line.strip() and not line.startswith("#")]

    def ignored(rel: str) -> bool:
        return any(fnmatch.fnmatch(rel, p.lstrip("/")) or fnmatch.fnmatch(rel.split("/")[0], p)
                   for p in patterns)

    for rel in (".venv", ".git"):
        assert ignored(rel), f".dockerignore lets {rel} into the build context"
    tool = _pyproject()["tool"]["setuptools"]
    needed = {"pyproject.toml", _pyproject()["project"]["readme"], "infra/docker/ray-node.sh",
              "infra/docker/requirements.py", *tool["package-dir"].values()}
    for rel in needed:
        assert (ROOT / rel).exists(), rel
        assert not ignored(rel), f".dockerignore drops {rel}, which the images need"


def test_deploy_doc_names_only_files_that_exist():
    doc = DEPLOY_DOC.read_text()
    assert "static" in doc.lower(), "the guide must say how far the manifests are validated"
    paths = set(re.findall(r"`((?:infra|docs|scripts|cluster)/[\w./-]+)`", doc))
    assert any(p.startswith("infra/k8s/") for p in paths)
    for rel in paths:
        assert (ROOT / rel).exists(), f"docs/deploy.md names {rel}, which does not exist"


def test_every_shipped_folder_is_a_listed_package():
    # setuptools ships a folder below a package only as a listed package (a stray folder of
    # package data is deprecated and may be dropped by later setuptools).
    tool = _pyproject()["tool"]["setuptools"]
    listed, mapping = set(tool["packages"]), tool["package-dir"]
    missing = []
    for name, folder in mapping.items():
        for sub in (ROOT / folder).rglob("*"):
            if not sub.is_dir() or "__pycache__" in sub.parts:
                continue
            dotted = ".".join([name, *sub.relative_to(ROOT / folder).parts])
            if any(f.is_file() for f in sub.iterdir()) and dotted not in listed:
                missing.append(dotted)
    assert not missing, f"pyproject.toml [tool.setuptools] packages lacks {missing}"


# -- the sandbox of untrusted programs (docs/sandbox.md) ------------------------------------------

def test_render_pods_are_locked_down():
    spec = _groups()["render"]["template"]["spec"]
    assert spec["securityContext"]["seccompProfile"]["type"] in {"RuntimeDefault", "Localhost"}
    ray_container = spec["containers"][0]
    ctx = ray_container["securityContext"]
    assert ctx["readOnlyRootFilesystem"] is True and ctx["allowPrivilegeEscalation"] is False
    assert ctx["capabilities"]["drop"] == ["ALL"] and "add" not in ctx["capabilities"]
    writable = {m["mountPath"] for m in ray_container["volumeMounts"] if not m.get("readOnly")}
    assert "/tmp" in writable, "workers' private folders and Ray's session live in /tmp"
    for owner, pod in _pod_specs():
        assert pod["securityContext"].get("seccompProfile"), owner
    for name, group in _groups().items():
        for c in group["template"]["spec"]["containers"]:
            assert c["securityContext"]["allowPrivilegeEscalation"] is False, f"{name}/{c['name']}"
            assert c["securityContext"]["capabilities"]["drop"] == ["ALL"], f"{name}/{c['name']}"


def test_a_network_policy_confines_the_render_pods_to_the_ray_cluster():
    render_labels = _groups()["render"]["template"]["metadata"]["labels"]
    (policy,) = [p for p in _k8s("NetworkPolicy")
                 if p["spec"]["podSelector"]["matchLabels"].items() <= render_labels.items()]
    spec = policy["spec"]
    assert set(spec["policyTypes"]) == {"Ingress", "Egress"}
    cluster = _raycluster()["metadata"]["name"]
    peers = [peer for rule in spec["egress"] for peer in rule["to"]]
    assert {"ray.io/cluster": cluster} in [p.get("podSelector", {}).get("matchLabels")
                                           for p in peers]
    (sts,) = _k8s("StatefulSet")
    redis_labels = sts["spec"]["template"]["metadata"]["labels"]
    for peer in peers:
        labels = peer.get("podSelector", {}).get("matchLabels", {})
        assert labels and not labels.items() <= redis_labels.items(), "render pods reach Redis"
        assert "ipBlock" not in peer, "render pods reach addresses outside the cluster"
    dns = [r for r in spec["egress"] if any(p.get("podSelector", {}).get("matchLabels") ==
                                            {"k8s-app": "kube-dns"} for p in r["to"])]
    assert dns and {p["port"] for r in dns for p in r["ports"]} == {53}


def test_every_ray_container_authenticates_with_the_ray_token():
    for name, group in _groups().items():
        for container in group["template"]["spec"]["containers"]:
            env = {e["name"]: e for e in container.get("env", [])}
            assert env["RAY_AUTH_MODE"]["value"] == "token", f"{name}/{container['name']}"
            ref = env["RAY_AUTH_TOKEN"]["valueFrom"]["secretKeyRef"]
            assert ref["name"] == "matfarm-ray-token", f"{name}/{container['name']}"


def test_the_runner_names_the_isolation_of_its_workers():
    head = _groups()["head"]["template"]["spec"]["containers"]
    (runner,) = [c for c in head if c["name"] == "runner"]
    assert _env(runner)["MATFARM_ISOLATION"] in {"strict", "basic"}
