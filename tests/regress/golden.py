#!/usr/bin/python3
"""Golden results of the example decks, in three layers (tests/regress/README.md):
the validator's verdict (run_and_check.sh checks every mesh), the output files' hashes, and
bands around the final mesh's metrics. A golden file carries a signature over its content, so
that a hand edit fails the suite: golden files are made by scripts/update-golden only.

  golden.py make  DECK_NAME OUTPUT_DIR QUALITY_JSON GOLDEN_JSON   (scripts/update-golden)
  golden.py check OUTPUT_DIR QUALITY_JSON GOLDEN_JSON             (run_and_check.sh)
  golden.py verify GOLDEN_JSON...                                  (the signature only)

check fails on a metric outside its band; a changed hash with every metric in its band is
reported and fails only with TETFRONT_GOLDEN_EXACT=1, because glibc's libm picks code paths by
CPU, and a last-bit difference in a logarithm changes a mesh's bytes, not its quality.
"""
import hashlib, json, os, sys

MESH_SUFFIXES = (".msh", ".vtu", ".mesh", ".node", ".ele", ".face")
BANDS = {"tets_rel": 0.03, "mean_radius_ratio_abs": 0.01, "min_dihedral_deg_abs": 3.0, "slivers_extra": 0}
SALT = "tetfront golden v1"


def signature(golden):
    body = {k: v for k, v in golden.items() if k != "signature"}
    return hashlib.sha256((SALT + json.dumps(body, sort_keys=True)).encode()).hexdigest()


def mesh_hashes(out_dir):
    hashes = {}
    for folder, _, files in os.walk(out_dir):
        for name in sorted(files):
            if name.endswith(MESH_SUFFIXES):
                path = os.path.join(folder, name)
                hashes[os.path.relpath(path, out_dir)] = hashlib.sha256(open(path, "rb").read()).hexdigest()
    return dict(sorted(hashes.items()))


def metrics(quality_json):
    q = json.load(open(quality_json))
    return {"tets": q["tets"], "mean_radius_ratio": round(q["radius_ratio"]["mean"], 6),
            "min_dihedral_deg": round(q["dihedral_deg"]["min"], 4), "slivers": q["slivers"]}


def load_verified(path):
    golden = json.load(open(path))
    if golden.get("signature") != signature(golden):
        sys.exit(f"FAIL: {path} was edited by hand (its signature does not match): "
                 "regenerate it with scripts/update-golden")
    return golden


def main(argv):
    mode = argv[1] if len(argv) > 1 else ""
    if mode == "make" and len(argv) == 6:
        golden = {"deck": argv[2], "files": mesh_hashes(argv[3]), "metrics": metrics(argv[4]), "bands": BANDS}
        golden["signature"] = signature(golden)
        with open(argv[5], "w") as f:
            json.dump(golden, f, indent=2, sort_keys=True)
            f.write("\n")
        return 0
    if mode == "verify" and len(argv) > 2:
        for path in argv[2:]:
            load_verified(path)
        print(f"{len(argv) - 2} golden file(s) signed")
        return 0
    if mode == "check" and len(argv) == 5:
        golden = load_verified(argv[4])
        now, then, bands = metrics(argv[3]), golden["metrics"], golden["bands"]
        outside = []
        if abs(now["tets"] - then["tets"]) > bands["tets_rel"] * then["tets"]:
            outside.append(f"tets {now['tets']} vs golden {then['tets']} (band +-{100 * bands['tets_rel']:g} %)")
        if abs(now["mean_radius_ratio"] - then["mean_radius_ratio"]) > bands["mean_radius_ratio_abs"]:
            outside.append(f"mean radius ratio {now['mean_radius_ratio']} vs golden {then['mean_radius_ratio']} "
                           f"(band +-{bands['mean_radius_ratio_abs']})")
        if now["min_dihedral_deg"] < then["min_dihedral_deg"] - bands["min_dihedral_deg_abs"]:
            outside.append(f"min dihedral {now['min_dihedral_deg']} deg vs golden {then['min_dihedral_deg']} "
                           f"(at most {bands['min_dihedral_deg_abs']} deg lower)")
        if now["slivers"] > then["slivers"] + bands["slivers_extra"]:
            outside.append(f"slivers {now['slivers']} vs golden {then['slivers']}")
        changed = [f for f, h in golden["files"].items() if mesh_hashes(argv[2]).get(f) != h]
        changed += [f for f in mesh_hashes(argv[2]) if f not in golden["files"]]
        for line in outside:
            print(f"FAIL: golden {golden['deck']}: {line}")
        if changed:
            print(f"golden {golden['deck']}: {len(changed)} file(s) differ from the golden bytes: "
                  f"{', '.join(sorted(changed))}" + ("" if outside else "; every metric is within its band"))
        if outside or (changed and os.environ.get("TETFRONT_GOLDEN_EXACT") == "1"):
            print("if the change is intended, run scripts/update-golden and commit tests/regress/")
            return 1
        print(f"golden {golden['deck']}: metrics within bands" + ("" if changed else ", files identical"))
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
