#!/usr/bin/env python3
"""GPU step benchmark on the slab-impact scene (unittest/gpu/in.gpu_scene) at several DE sizes:
our CPU path on one core and the device-resident step (run style verlet/gpu), measured in the
same run on the same host. GPU cases: deterministic gather with the host's neighbour list
(neigh no), deterministic and atomic accumulation with contact detection on the device
(neigh yes), and the deterministic one without CUDA graphs. Every case re-neighbours as
"neigh_modify delay 0 every N check yes" (--every, 10 by default). Writes JSON and Markdown.
  python3 bench/gpu_step_bench.py --build BUILD --out DIR [--scales 1,0.52,0.19]"""
import argparse
import json
import os
import re
import subprocess
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SCENE = os.path.join(ROOT, "unittest", "gpu", "in.gpu_scene")
CASE = os.path.join(ROOT, "examples", "slab-impact")


CASES = (  # tag, gpu, package gpu keywords
    ("cpu1", False, ()),
    ("gpu_det_hostneigh", True, ("deterministic", "yes", "neigh", "no")),
    ("gpu_det", True, ("deterministic", "yes", "neigh", "yes")),
    ("gpu_atomic", True, ("deterministic", "no", "neigh", "yes")),
    ("gpu_det_nograph", True, ("deterministic", "yes", "neigh", "yes", "graph", "no")),
)


def run(lmp, scale, steps, gpu, pk, out, tag, every):
    log = os.path.join(out, f"log.{tag}")
    inp = os.path.join(out, f"in.{tag}")
    with open(inp, "w") as f:
        f.write(f"include {SCENE}\nneigh_modify delay 0 every {every} check yes\nthermo {steps}\nrun {steps}\n")
    args = [lmp, "-in", inp, "-log", log, "-screen", "none", "-nocite",
            "-var", "slab", os.path.join(CASE, "cache", f"slab_{scale}.data"),
            "-var", "impactor", os.path.join(CASE, "cache", f"impactor_{scale}.data"),
            "-var", "scale", str(scale), "-var", "gap", str(0.0002 * float(scale))]
    if gpu:
        args += ["-sf", "gpu", "-pk", "gpu", "1", *pk]
    t0 = time.time()
    p = subprocess.run(args, capture_output=True, text=True)
    wall = time.time() - t0
    text = open(log).read() if os.path.exists(log) else ""
    if p.returncode != 0:
        return {"case": tag, "error": (p.stdout + p.stderr + text)[-800:]}
    loop = re.findall(r"Loop time of ([\d.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", text)[-1]
    t, n, des = float(loop[0]), int(loop[1]), int(loop[2])
    links = sum(int(x) for x in re.findall(r"create_links: (\d+) links", text))    # slab + impactor
    mem = re.search(r"device memory ([\d.]+) MB on rank 0 \((\d+) bytes per DE, (\d+) links, (\d+) contact", text)
    r = {"case": tag, "scale": scale, "des": des, "links": links, "steps": n, "loop_s": t, "wall_s": wall,
         "steps_per_s": n / t, "particle_steps_per_s": des * n / t, "link_updates_per_s": links * n / t}
    # where the time goes: LAMMPS's timer breakdown (with the GPU step, "Pair" is device time)
    phases = dict((k, float(v)) for k, v in re.findall(r"^(Pair|Bond|Neigh|Comm|Output|Modify|Other)\s*\|\s*([\d.eE+-]+)", text, re.M))
    builds = re.findall(r"Neighbor list builds = (\d+)", text)
    r.update(phases_s=phases, neighbor_builds=int(builds[-1]) if builds else None)
    if mem:
        r.update(device_mb=float(mem.group(1)), device_bytes_per_de=int(mem.group(2)),
                 contact_candidates=int(mem.group(4)))
    return r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(HERE, "results"))
    ap.add_argument("--scales", default="1,0.52,0.19")
    ap.add_argument("--cpu-steps", default="200,40,4")
    ap.add_argument("--gpu-steps", default="5000,2000,400")
    ap.add_argument("--every", default="10")
    ap.add_argument("--cases", default=",".join(c[0] for c in CASES))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    lmp = os.path.join(a.build, "lmp")
    rows = []
    for scale, ncpu, ngpu in zip(a.scales.split(","), a.cpu_steps.split(","), a.gpu_steps.split(",")):
        t0 = time.time()
        subprocess.run(["bash", os.path.join(CASE, "make_specimen.sh"), os.path.join(a.build, "dem_specimen"), scale],
                       cwd=CASE, check=True, capture_output=True)
        print(f"scale {scale}: specimen in {time.time() - t0:.0f} s", flush=True)
        for name, gpu, pk in CASES:
            if name not in a.cases.split(","):
                continue
            r = run(lmp, scale, int(ngpu if gpu else ncpu), gpu, pk, a.out, f"s{scale}_{name}", a.every)
            rows.append(r)
            print(json.dumps(r), flush=True)
    host = subprocess.run(["nvidia-smi", "-L"], capture_output=True, text=True).stdout.strip()
    json.dump({"host": host, "rows": rows}, open(os.path.join(a.out, "gpu_step_bench.json"), "w"), indent=1)
    with open(os.path.join(a.out, "gpu_step_bench.md"), "w") as f:
        f.write(f"Host: {host}\n\n| case | DEs | links | steps/s | particle-steps/s | link-updates/s | "
                "device B/DE | speed-up vs 1 CPU core | neighbour builds | Pair / Neigh / Modify+Output s |\n"
                "|---|---|---|---|---|---|---|---|---|---|\n")
        cpu = {r["scale"]: r for r in rows if "cpu1" in r["case"] and "error" not in r}
        for r in rows:
            if "error" in r:
                f.write(f"| {r['case']} | error | | | | | | | | |\n")
                continue
            sp = r["steps_per_s"] / cpu[r["scale"]]["steps_per_s"] if r["scale"] in cpu else float("nan")
            ph = r.get("phases_s", {})
            f.write(f"| {r['case']} | {r['des']} | {r['links']} | {r['steps_per_s']:.4g} | "
                    f"{r['particle_steps_per_s']:.3g} | {r['link_updates_per_s']:.3g} | "
                    f"{r.get('device_bytes_per_de', '-')} | {sp:.1f} | {r.get('neighbor_builds')} | "
                    f"{ph.get('Pair', 0):.3g} / {ph.get('Neigh', 0):.3g} / {ph.get('Modify', 0) + ph.get('Output', 0):.3g} |\n")


if __name__ == "__main__":
    main()
