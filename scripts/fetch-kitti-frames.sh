#!/usr/bin/env bash
# Gathers the labelled KITTI object frames the recognition was trained and evaluated on
# (configs/recognition/kitti-frames.tsv: each file's public GitHub repository, commit,
# path and SHA-256) into DIR in KITTI's layout: velodyne/ID.bin, label_2/ID.txt,
# calib/ID.txt. The repository keeps only this list: the frames are KITTI's (Geiger et
# al., CC BY-NC-SA 3.0, non-commercial), redistributed as demo data by those projects.
#   scripts/fetch-kitti-frames.sh DIR
# Each file comes from raw.githubusercontent.com at its commit, or, with
# COSIM_MIRRORS=PATH, from a local clone PATH/OWNER+NAME/repo (git show COMMIT:PATH).
# A file whose SHA-256 differs from the list's is refused, and nothing of it is kept.
set -euo pipefail
dir=${1:?usage: scripts/fetch-kitti-frames.sh DIR}
list="$(dirname "$0")/../configs/recognition/kitti-frames.tsv"
ext() { [ "$1" = velodyne ] && echo bin || echo txt; }
n=0
while IFS=$'\t' read -r frame kind repo commit path sha; do
  [[ -z "$frame" || "$frame" == \#* ]] && continue
  mkdir -p "$dir/$kind"
  out="$dir/$kind/$frame.$(ext "$kind")"
  if [ -f "$out" ] && [ "$(sha256sum < "$out" | cut -d' ' -f1)" = "$sha" ]; then n=$((n + 1)); continue; fi
  tmp="$out.part"
  mirror="${COSIM_MIRRORS:-}/${repo/\//+}/repo"
  if [ -n "${COSIM_MIRRORS:-}" ] && [ -d "$mirror" ]; then
    git_dir=$mirror; [ -d "$mirror/.git" ] && git_dir=$mirror/.git
    git --git-dir="$git_dir" show "$commit:$path" > "$tmp"
  else
    curl -fsSL "https://raw.githubusercontent.com/$repo/$commit/$path" -o "$tmp"
  fi
  got=$(sha256sum < "$tmp" | cut -d' ' -f1)
  if [ "$got" != "$sha" ]; then
    rm -f "$tmp"
    echo "fetch-kitti-frames: $repo@$commit:$path has SHA-256 $got, the list says $sha" >&2
    exit 1
  fi
  mv "$tmp" "$out"
  n=$((n + 1))
done < "$list"
echo "fetch-kitti-frames: $((n / 3)) frames in $dir"
