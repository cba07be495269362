#!/usr/bin/env bash
# Fetches the photos that vitrail's defaults are judged on and that it does not ship: OpenCV's
# sample photos (Debian's opencv-doc) and scikit-image's (python3-skimage), from Debian's
# package archive.  The packages are downloaded, not installed (no root, nothing else changes),
# and only the photos are kept, in DIR.  Their licences are the packages' own (see their
# copyright files, kept beside the photos); they are test inputs here and are not
# redistributed with vitrail.  Idempotent: a DIR that holds every photo is left as it is.
#   scripts/fetch_unseen_photos.sh DIR
# tests/segment/unseen_photos_test.cpp reads DIR (its ctest fixture runs this script).
set -euo pipefail
if [ $# -ne 1 ]; then
  echo "usage: scripts/fetch_unseen_photos.sh DIR" >&2
  exit 2
fi
dir=$1
# package, folder in it, photos (keep in step with unseen_photos_test.cpp)
opencv=(opencv-doc usr/share/doc/opencv-doc/examples/data
        messi5.jpg HappyFish.jpg baboon.jpg squirrel_cls.jpg starry_night.jpg fruits.jpg butterfly.jpg
        building.jpg home.jpg)
skimage=(python3-skimage usr/lib/python3/dist-packages/skimage/data
         hubble_deep_field.jpg motorcycle_left.png retina.jpg ihc.png)

missing=0
for p in "${opencv[@]:2}" "${skimage[@]:2}"; do [ -s "$dir/$p" ] || missing=1; done
((missing)) || exit 0

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$dir"
fetch() {
  local package=$1 folder=$2
  shift 2
  if ! (cd "$work" && apt-get download "$package" >"$work/$package.log" 2>&1); then
    # A machine whose packages were installed from an image may have no package lists yet.
    if [ "$(id -u)" = 0 ] && apt-get update -qq >/dev/null 2>&1 &&
       (cd "$work" && apt-get download "$package" >"$work/$package.log" 2>&1); then
      :
    else
      echo "fetch_unseen_photos: apt-get download $package failed (is Debian's archive reachable?):" >&2
      tail -3 "$work/$package.log" >&2
      exit 1
    fi
  fi
  local deb
  deb=$(ls "$work/${package}"_*.deb)
  local members=()
  for p in "$@"; do members+=("./$folder/$p"); done
  members+=("./usr/share/doc/$package/copyright")
  dpkg-deb --fsys-tarfile "$deb" | tar -x -C "$work" "${members[@]}"
  for p in "$@"; do
    cp "$work/$folder/$p" "$dir/.$p.part"
    mv "$dir/.$p.part" "$dir/$p"
  done
  cp "$work/usr/share/doc/$package/copyright" "$dir/$package.copyright"
  rm -f "$deb"
}
fetch "${opencv[@]}"
fetch "${skimage[@]}"
echo "fetch_unseen_photos: $(( ${#opencv[@]} + ${#skimage[@]} - 4 )) photos in $dir" >&2
