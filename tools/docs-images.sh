#!/usr/bin/env bash
# Makes the pictures of Documentation~/index.md with the command line's software renderer:
# a session from the Noise Lava sample seed, its first population, the population after a few
# rated steps, and one individual in each preview scene and on each mesh.
# usage: tools/docs-images.sh   (from the repository root; builds the CLI into a temporary folder)
set -euo pipefail
cd "$(dirname "$0")/.."
images=Packages/com.polimi.shaderevo/Documentation~/images
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
dotnet build cli -c Release -o "$work/cli" >/dev/null
shaderevo() { "$work/cli/shaderevo" "$@"; }

session="$work/session"
shaderevo init "$session" --seed "Packages/com.polimi.shaderevo/Samples~/Seeds/Noise Lava.shadergraph" --population 8 --rng 4 >/dev/null
shaderevo sheet "$session" --size 96 --png "$images/window-first-population.png" >/dev/null 2>&1
# Four steps of a user who likes the first two variants, then each step's first offspring.
for step in 1 2 3 4; do
    ids=$(shaderevo list "$session" --json | python3 -c 'import json,sys; print(" ".join(str(m["id"]) for m in json.load(sys.stdin)["individuals"][-2:]))')
    for id in $ids; do shaderevo rate "$session" "$id" up >/dev/null; done
    shaderevo breed "$session" >/dev/null
done
shaderevo sheet "$session" --size 96 --png "$images/window-after-four-steps.png" >/dev/null 2>&1

graph="Packages/com.polimi.shaderevo/Samples~/Seeds/Noise Lava.shadergraph"
for scene in default cornell darkroom checker; do
    shaderevo render "$graph" --scene "$scene" --time 1 --size 128 --out "$images/scene-$scene.png" >/dev/null
done
for mesh in sphere cube capsule quad; do
    shaderevo render "$graph" --mesh "$mesh" --size 128 --out "$images/mesh-$mesh.png" >/dev/null
done
echo "pictures written to $images"
