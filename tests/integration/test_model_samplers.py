# SPDX-License-Identifier: GPL-3.0-or-later
"""Model samplers with a tiny LLaVA-NeXT built and trained here: checkpoint loading and
merging, the chat template, seeded generation, extraction, and ``matfarm run --sampler hf``
end to end with N/K accounting when most outputs are invalid. vLLM runs where it can."""

from __future__ import annotations

import asyncio
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from matfarm import cli
from matfarm.errors import InputError
from matfarm.jobs.inputs import prepare_input
from matfarm.samplers.base import SampleRequest
from matfarm.samplers.checkpoint import PROVENANCE, apply_checkpoint, load_base
from matfarm.samplers.generation import GenParams
from matfarm.samplers.hf import HFSampler, HFSettings
from matfarm.samplers.prompts import FINETUNED
from tests import tiny_llava

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "images" / "brick_variant.jpg"
pytest.importorskip("peft", reason="the hf sampler tests need peft (pip install '.[test]')")


@pytest.fixture(scope="module")
def image_jpeg():
    return prepare_input(EXAMPLE)


@pytest.fixture(scope="module")
def tiny(tmp_path_factory, image_jpeg):
    """(base folder, checkpoint folder, the trained peft model, a batch of inputs)."""
    torch.set_num_threads(2)
    root = tmp_path_factory.mktemp("tiny")
    base = tiny_llava.build_base(root / "base", image_jpeg, steps=150)
    peft_model, loss = tiny_llava.train_checkpoint(base, image_jpeg, root / "ckpt", steps=40)
    assert loss < 0.5, f"the tiny model did not learn its responses (loss {loss})"
    _, processor = load_base(base, "float32")
    batch = tiny_llava._batch(processor, image_jpeg, (1, 1, 1, 1, 1))
    batch.pop("labels")
    return base, root / "ckpt", peft_model, batch


@pytest.fixture(scope="module")
def merged(tiny, tmp_path_factory):
    base, ckpt, _, _ = tiny
    out = tmp_path_factory.mktemp("merged") / "model"
    proc = subprocess.run([sys.executable, "-m", "matfarm.cli", "model", "merge", str(base),
                           str(ckpt), "--out", str(out)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert "LoRA layers: 14 (scale 4)" in proc.stdout
    return out


def _logits(model, batch):
    with torch.no_grad():
        return model(**batch).logits


def test_merge_equals_peft_merge_and_unload(tiny):
    base, ckpt, peft_model, batch = tiny
    model, _ = load_base(base, "float32")
    before = _logits(model, batch)
    report = apply_checkpoint(model, ckpt)
    assert (report.projector_tensors, report.lora_pairs, report.scale) == (4, 14, 4.0)
    reference = _logits(peft_model.merge_and_unload(), batch)
    ours = _logits(model, batch)
    assert (ours - before).abs().max() > 1e-2  # the checkpoint changes the model
    assert torch.allclose(ours, reference, atol=1e-4), (ours - reference).abs().max()


def test_merge_command_writes_a_plain_checkpoint(tiny, merged):
    base, ckpt, _, batch = tiny
    loaded, _ = load_base(merged, "float32")
    reference, _ = load_base(base, "float32")
    apply_checkpoint(reference, ckpt)
    assert torch.allclose(_logits(loaded, batch), _logits(reference, batch), atol=1e-5)
    record = json.loads((merged / PROVENANCE).read_text())
    assert set(record["sha256"]) == {"base_model.bin", "adapter_model.bin"}
    again = subprocess.run([sys.executable, "-m", "matfarm.cli", "model", "merge", str(base),
                            str(ckpt), "--out", str(merged)], capture_output=True, text=True)
    assert again.returncode == 2 and "not empty" in again.stderr


def test_split_for_vllm_is_a_loadable_peft_adapter(tiny, tmp_path):
    from peft import PeftModel

    from matfarm.samplers.checkpoint import split_for_vllm

    base, ckpt, _, batch = tiny
    split_for_vllm(base, ckpt, tmp_path / "base", tmp_path / "lora", "float32")
    config = json.loads((tmp_path / "lora" / "adapter_config.json").read_text())
    assert config["task_type"] == "CAUSAL_LM" and config["r"] == 8
    with_projector, _ = load_base(tmp_path / "base", "float32")
    served = PeftModel.from_pretrained(with_projector, str(tmp_path / "lora")).merge_and_unload()
    reference, _ = load_base(base, "float32")
    apply_checkpoint(reference, ckpt)
    assert torch.allclose(_logits(served, batch), _logits(reference, batch), atol=1e-4)


def test_bad_checkpoints_are_refused(tiny, tmp_path):
    base, ckpt, _, _ = tiny
    model, _ = load_base(base, "float32")
    bad = tmp_path / "bad"
    bad.mkdir()
    weights = torch.load(ckpt / "base_model.bin", weights_only=True)
    key = next(iter(weights))
    torch.save({key: torch.zeros(3, 3)}, bad / "base_model.bin")
    with pytest.raises(InputError, match="shape"):
        apply_checkpoint(model, bad)

    class Payload:  # a pickle that would run code when loaded without weights_only
        def __reduce__(self):
            return (os.system, ("touch " + str(tmp_path / "pwned"),))

    torch.save({key: Payload()}, bad / "base_model.bin")
    with pytest.raises(InputError, match="not a tensor file"):
        apply_checkpoint(model, bad)
    assert not (tmp_path / "pwned").exists()
    (bad / "base_model.bin").unlink()
    adapter = torch.load(ckpt / "adapter_model.bin", weights_only=True)
    adapter["base_model.model.language_model.lm_head.weight"] = torch.zeros(2, 2)
    torch.save(adapter, bad / "adapter_model.bin")
    (bad / "adapter_config.json").write_text((ckpt / "adapter_config.json").read_text())
    with pytest.raises(InputError, match="not a LoRA"):
        apply_checkpoint(model, bad)
    with pytest.raises(InputError, match="neither"):
        apply_checkpoint(model, tmp_path)


def _stream(sampler, image_jpeg, **kw):
    async def go():
        return [c async for c in sampler.stream(SampleRequest(image_jpeg=image_jpeg, **kw))]
    return asyncio.run(go())


def test_prompt_is_the_training_prompt_with_no_system_message(merged, image_jpeg):
    sampler = HFSampler(HFSettings(model=str(merged)))
    text = sampler.prompt_text
    assert text == ("<|begin_of_text|><|start_header_id|>user<|end_header_id|>\n\n<image>\n"
                    f"{FINETUNED}<|eot_id|><|start_header_id|>assistant<|end_header_id|>\n\n")
    ids = sampler._inputs(image_jpeg, 1)["input_ids"][0].tolist()
    assert ids.count(sampler.tokenizer.bos_token_id) == 1 and ids[0] == \
        sampler.tokenizer.bos_token_id


def test_hf_and_vllm_get_the_same_ids_with_one_bos(merged, image_jpeg):
    from PIL import Image
    from transformers import AutoProcessor

    from matfarm.samplers.prompts import model_prompt
    from matfarm.samplers.vllm_backend import engine_prompt

    sampler = HFSampler(HFSettings(model=str(merged)))
    tok = sampler.tokenizer
    bos, image_id = tok.bos_token_id, sampler.model.config.image_token_index
    # Like LLaMA 3's, the tokenizer adds BOS by default and the template writes one: a text
    # prompt tokenised the default way (what vLLM does with a text prompt) has two.
    assert tok("x")["input_ids"][0] == bos
    assert tok(sampler.prompt_text)["input_ids"][:2] == [bos, bos]
    hf_ids = sampler._inputs(image_jpeg, 1)["input_ids"][0].tolist()
    image = Image.open(EXAMPLE)
    request = engine_prompt(model_prompt(AutoProcessor.from_pretrained(str(merged)),
                                         "finetuned"), image)
    vllm_ids = request["prompt_token_ids"]
    assert set(request) == {"prompt_token_ids", "multi_modal_data"}
    assert request["multi_modal_data"] == {"image": image}
    for ids in (hf_ids, vllm_ids):
        assert ids[0] == bos and ids.count(bos) == 1
    # One sequence: vLLM expands the one placeholder for the image as the processor did.
    assert vllm_ids.count(image_id) == 1 and hf_ids.count(image_id) > 1
    collapsed = [t for j, t in enumerate(hf_ids) if t != image_id or hf_ids[j - 1] != image_id]
    assert collapsed == vllm_ids


def test_seeded_generation_is_reproducible_and_batch_independent(merged, image_jpeg):
    params = GenParams(max_tokens=96)
    by4 = HFSampler(HFSettings(model=str(merged), params=params, batch=4))
    by3 = HFSampler(HFSettings(model=str(merged), params=params, batch=3))
    first = _stream(by4, image_jpeg, n=8, seed=5)
    assert [c.index for c in first] == list(range(8))
    assert [c.response for c in _stream(by4, image_jpeg, n=8, seed=5)] == \
        [c.response for c in first]
    assert [c.response for c in _stream(by3, image_jpeg, n=8, seed=5)] == \
        [c.response for c in first]
    resumed = _stream(by3, image_jpeg, n=8, seed=5, start=5)
    assert [c.response for c in resumed] == [c.response for c in first[5:]]
    other = _stream(by4, image_jpeg, n=8, seed=6)
    assert [c.response for c in other] != [c.response for c in first]
    # What the tiny model learnt: each response is one of the trained ones, typed as such.
    kinds = {r: k for r, k in tiny_llava.RESPONSES}
    outcomes = [kinds.get(c.response) for c in first + other]
    assert None not in outcomes, [c.response for c in first + other]
    for c in first + other:
        expected = kinds[c.response]
        assert c.error_kind == (expected if expected in ("syntax", "policy") else None)


def _run(args, out):
    env = {**os.environ, "MATFARM_CACHE_DIR": str(out.parent / "cache")}
    proc = subprocess.run([sys.executable, "-m", "matfarm.cli", "run", str(EXAMPLE),
                           "--sampler", "hf", *args, "--out", str(out)],
                          capture_output=True, text=True, env=env, timeout=600)
    result = json.loads((out / "result.json").read_text()) if (out / "result.json").exists() \
        else None
    return proc, result


@pytest.mark.blender
@pytest.mark.ray
def test_run_with_the_hf_sampler_end_to_end(tiny, merged, tmp_path):
    base, ckpt, _, _ = tiny
    args = ["--n", "16", "--k", "3", "--mcmc-iters", "2", "--seed", "3", "--preset", "test"]
    proc, result = _run(["--model", str(merged), *args], tmp_path / "ray")
    assert proc.returncode == 0, proc.stderr[-2000:]
    cands = result["candidates"]
    valid = [c["index"] for c in cands if c["valid"]]
    # Sequential accounting: n ends at the K-th valid candidate (or at N), k/n.
    assert result["k"] == len(valid) >= 1 and result["n"] == len(cands)
    assert result["n"] == (valid[-1] + 1 if len(valid) == 3 else 16)
    assert result["correctness"] == pytest.approx(result["k"] / result["n"])
    assert result["n"] > result["k"]  # invalid outputs are tried and counted
    kinds = {c["error_kind"] for c in cands if not c["valid"]}
    assert kinds <= {"syntax", "policy", "runtime"} and kinds & {"syntax", "policy"}
    assert all(c["origin"].startswith("hf:model#3.") for c in cands)
    folder = tmp_path / "ray" / "candidates"
    for c in cands:
        response = (folder / f"cand_{c['index']:03d}_response.txt").read_text()
        assert response.strip()
    assert result["best"] is not None and (tmp_path / "ray" / "best.blend").stat().st_size
    # The same job in one process, the checkpoint merged on load: the same candidates.
    proc, local = _run(["--model", str(base), "--adapter", str(ckpt), *args, "--local"],
                       tmp_path / "local")
    assert proc.returncode == 0, proc.stderr[-2000:]
    strip = [(c["index"], c["valid"], c["error_kind"]) for c in cands]
    assert [(c["index"], c["valid"], c["error_kind"]) for c in local["candidates"]] == strip


@pytest.mark.blender
def test_a_model_that_writes_no_valid_program(tiny, tmp_path, image_jpeg):
    random_base = tiny_llava.build_base(tmp_path / "random", image_jpeg, steps=0)
    proc, result = _run(["--model", str(random_base), "--n", "4", "--k", "2", "--mcmc-iters",
                         "3", "--max-tokens", "32", "--local"], tmp_path / "out")
    assert proc.returncode == 1, proc.stderr[-2000:]
    assert (result["n"], result["k"], result["selected"], result["best"]) == (4, 0, None, None)
    assert all(not c["valid"] and c["error_kind"] for c in result["candidates"])


def test_bad_model_choices_fail_before_any_work(tmp_path, capsys, monkeypatch):
    cases = [(["--model", str(tmp_path / "missing")], "no such model folder"),
             ([], "needs a model folder"),
             (["--model", str(tmp_path), "--sampling", "wild"], "unknown sampling preset"),
             (["--model", str(tmp_path), "--prompt", "chatty"], "unknown prompt"),
             (["--model", str(tmp_path), "--top-p", "0"], "top_p"),
             (["--model", str(tmp_path), "--openai-dialect", "vllm"],
              "--openai-dialect is for --sampler openai")]
    # the first through the real command line; the others in this process (the same main):
    # a choice that started any work would start Ray here and not return 2
    proc, _ = _run(cases[0][0], tmp_path / "out")
    assert proc.returncode == 2 and cases[0][1] in proc.stderr, proc.stderr
    monkeypatch.setenv("MATFARM_CACHE_DIR", str(tmp_path / "cache"))
    for args, message in cases[1:]:
        try:
            code = cli.main(["run", str(EXAMPLE), "--sampler", "hf", *args,
                             "--out", str(tmp_path / "out")])
        except SystemExit as exit_:  # argparse's own refusals
            code = exit_.code
        err = capsys.readouterr().err
        assert code == 2 and message in err, (args, err)
    assert not (tmp_path / "out").exists()


def _vllm_ready() -> str | None:
    try:
        import vllm  # noqa: F401
    except ImportError:
        return "vllm is not installed (it needs a CUDA machine)"
    return None if torch.cuda.is_available() else "no CUDA GPU"


async def _engine_prompt_ids(sampler, image_jpeg):
    import io

    from PIL import Image

    from matfarm.samplers.vllm_backend import engine_prompt, sampling_params

    image = Image.open(io.BytesIO(image_jpeg)).convert("RGB")
    final = None
    async for out in sampler.engine.generate(engine_prompt(sampler.prompt, image),
                                             sampling_params(GenParams(max_tokens=4), 1),
                                             "bos-check"):
        final = out
    return list(final.prompt_token_ids)


@pytest.mark.gpu
@pytest.mark.skipif(_vllm_ready() is not None, reason=str(_vllm_ready()))
def test_vllm_sampler_on_the_tiny_model(merged, image_jpeg):
    from matfarm.samplers.vllm_backend import VLLMSampler, VLLMSettings

    sampler = VLLMSampler(VLLMSettings(model=str(merged), params=GenParams(max_tokens=96),
                                       max_model_len=1024, gpu_memory_utilization=0.3))
    first = _stream(sampler, image_jpeg, n=6, seed=5)
    assert [c.index for c in first] == list(range(6))
    prompt_ids = asyncio.run(_engine_prompt_ids(sampler, image_jpeg))
    bos = sampler.prompt.token_ids[0]
    assert prompt_ids[0] == bos and prompt_ids.count(bos) == 1  # what the engine ran
    assert [c.response for c in _stream(sampler, image_jpeg, n=6, seed=5)] == \
        [c.response for c in first]
    kinds = {r for r, _ in tiny_llava.RESPONSES}
    assert sum(c.response in kinds for c in first) >= 4


@pytest.mark.blender
def test_run_with_the_openai_sampler_against_a_local_endpoint(tmp_path):
    import threading
    from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

    answers = [f"```python\n{tiny_llava.VALID}```", "No code today.",
               f"```python\n{tiny_llava.VALID}```"]
    seen = []

    class Endpoint(BaseHTTPRequestHandler):
        def do_POST(self):  # noqa: N802
            body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
            seen.append((self.path, self.headers.get("Authorization"), body))
            text = answers[len(seen) - 1] if len(seen) <= len(answers) else "no"
            reply = json.dumps({"choices": [{"message": {"role": "assistant", "content": text},
                                             "finish_reason": "stop"}]}).encode()
            self.send_response(200)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(reply)))
            self.end_headers()
            self.wfile.write(reply)

        def log_message(self, *args):
            pass

    server = ThreadingHTTPServer(("127.0.0.1", 0), Endpoint)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    env = {**os.environ, "MATFARM_OPENAI_BASE_URL": f"http://127.0.0.1:{server.server_port}/v1",
           "MATFARM_OPENAI_API_KEY": "sk-test", "MATFARM_OPENAI_CONCURRENCY": "1",
           "MATFARM_CACHE_DIR": str(tmp_path / "cache")}
    try:
        proc = subprocess.run([sys.executable, "-m", "matfarm.cli", "run", str(EXAMPLE),
                               "--sampler", "openai", "--model", "served", "--n", "5", "--k",
                               "2", "--mcmc-iters", "0", "--local", "--openai-dialect", "vllm",
                               "--out",
                               str(tmp_path / "out")], capture_output=True, text=True, env=env,
                              timeout=600)
    finally:
        server.shutdown()
    assert proc.returncode == 0, proc.stderr[-2000:]
    result = json.loads((tmp_path / "out" / "result.json").read_text())
    assert [(c["valid"], c["error_kind"]) for c in result["candidates"]] == \
        [(True, None), (False, "syntax"), (True, None)]
    assert (result["n"], result["k"]) == (3, 2)
    path, auth, body = seen[0]
    assert path == "/v1/chat/completions" and auth == "Bearer sk-test"
    assert body["model"] == "served" and body["messages"][0]["role"] == "system"
    assert body["top_k"] == 10  # --openai-dialect vllm: the paper's top-k is sent
    assert "sk-test" not in proc.stderr + proc.stdout


@pytest.mark.skipif(not (ROOT / ".floors" / "transformers").is_dir(),
                    reason="the floor releases are not installed (scripts/setup.sh --test)")
def test_the_hf_path_runs_on_the_floor_releases():
    """Load (bfloat16 honoured), merge, one-BOS prompt and generate on transformers/peft/
    accelerate at pyproject's floors (tests/floor_check.py)."""
    from tests.unit.test_floors import floor_pins

    env = {**os.environ, "PYTHONPATH": str(ROOT / ".floors")}
    proc = subprocess.run([sys.executable, str(ROOT / "tests" / "floor_check.py")],
                          capture_output=True, text=True, env=env, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    got = json.loads(proc.stdout.strip().splitlines()[-1])
    assert got["versions"] == {k: v for k, v in floor_pins().items()
                               if k in ("transformers", "peft", "accelerate")}
    assert got["bf16_dtype"] == "torch.bfloat16" and got["lora_pairs"] == 14
    assert got["bos_count"] == 1 and got["bos_first"] and got["responses"] == 2
