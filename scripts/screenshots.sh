#!/usr/bin/env bash
# Re-takes the studio screenshots in docs/ from the sample data (offscreen, no display needed):
#   bash scripts/screenshots.sh [BUILD_DIR]   (default build/gui)
# The annotate shot adds one functional violation to a copy of sample image 3; the proposals shot reviews
# stand-in detections (the annotated boxes, one relabelled, one spurious) on an empty copy; the suggestions
# shot keeps image 3's boxes without their triplets; the predict shot runs the embedded model on image 19.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/gui}
studio="$build/app/ogsgg-studio"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sample=sample_data/teresa-like
python3 - "$sample" "$tmp" <<'PY'
import json, os, sys
sample, tmp = sys.argv[1], sys.argv[2]
names = json.load(open(f"{sample}/teresa-like-names.json"))
data = json.load(open(f"{sample}/teresa-like.json"))
def write(folder, images):
    os.makedirs(f"{tmp}/{folder}", exist_ok=True)
    json.dump(images, open(f"{tmp}/{folder}/{folder}.json", "w"))
    json.dump(names, open(f"{tmp}/{folder}/{folder}-names.json", "w"))
    os.symlink(os.path.abspath(f"{sample}/images"), f"{tmp}/{folder}/images")
sitting_on = names["rels"].index("sitting on")
violated = json.loads(json.dumps(data))
g = next(x for x in violated if x["id"] == 3)
people = [i for i, o in enumerate(g["objs"]) if names["objs"][o["v"]] == "person"]
chairs = [i for i, o in enumerate(g["objs"]) if names["objs"][o["v"]] == "chair"]
g["rels"].insert(0, {"si": people[1], "sv": g["objs"][people[1]]["v"], "di": chairs[0], "dv": g["objs"][chairs[0]]["v"], "v": [sitting_on]})
write("violated", violated)
write("empty", [{"id": x["id"], "w": x["w"], "h": x["h"], "objs": [], "rels": []} for x in data])
write("unrelated", [dict(x, rels=[]) for x in data])
proposals = []
for x in data:
    objs = []
    for i, o in enumerate(x["objs"]):
        v = (o["v"] + 1) % len(names["objs"]) if i == 0 else o["v"]
        objs.append({"v": v, "bb": o["bb"], "score": round(0.95 - 0.03 * i, 2)})
    objs.append({"v": 0, "bb": [500, 20, 40, 40], "score": 0.35})
    proposals.append({"id": x["id"], "w": x["w"], "h": x["h"], "objs": objs, "rels": []})
json.dump(proposals, open(f"{tmp}/proposals.json", "w"))
json.dump(names, open(f"{tmp}/proposals-names.json", "w"))
PY
export QT_QPA_PLATFORM=offscreen
onto=ontologies/teresa.owl
"$studio" "$onto" --dataset "$tmp/violated/violated.json" --image 3 --violation 1 --no-graphs --size 1400x860 --screenshot docs/studio-annotate.png
"$studio" "$onto" --dataset "$tmp/empty/empty.json" --image 3 --proposals "$tmp/proposals.json" --no-graphs --size 1800x650 --screenshot docs/studio-proposals.png
"$studio" "$onto" --dataset "$tmp/unrelated/unrelated.json" --image 3 --suggest --no-graphs --size 1800x700 --screenshot docs/studio-suggestions.png
"$studio" "$onto" --dataset "$sample/teresa-like.json" --image 19 --predict --size 1700x1150 --screenshot docs/studio-predict.png
echo "screenshots: docs/studio-{annotate,proposals,suggestions,predict}.png"
