#!/usr/bin/env bash
# Fetches the photos that vitrail's defaults are judged on and that it does not ship: OpenCV's
# sample photos (Debian's opencv-doc) and scikit-image's (python3-skimage), from Debian's
# package archive.  The packages are downloaded, not installed (no root needed, nothing else
# changes), and only the photos are kept, in DIR, each checked against its SHA-256 below (the
# versions of Debian 12, bookworm), so that the tests always judge the same pictures.  Their
# licences are the packages' own (their copyright files are kept beside the photos); they are
# test inputs here and are not redistributed with vitrail.  Idempotent: a DIR that holds every
# photo, each with its checksum, is left as it is.
#   scripts/fetch_sample_photos.sh DIR
# tests/segment/sample_photos_test.cpp reads DIR (its ctest fixture runs this script).
set -euo pipefail
if [ $# -ne 1 ]; then
  echo "usage: scripts/fetch_sample_photos.sh DIR" >&2
  exit 2
fi
dir=$1
# package, folder in it, photos (keep in step with sample_photos_test.cpp)
opencv=(opencv-doc usr/share/doc/opencv-doc/examples/data
        messi5.jpg HappyFish.jpg baboon.jpg squirrel_cls.jpg starry_night.jpg fruits.jpg butterfly.jpg
        building.jpg home.jpg)
skimage=(python3-skimage usr/lib/python3/dist-packages/skimage/data
         hubble_deep_field.jpg motorcycle_left.png retina.jpg ihc.png)
declare -A sha256=(
  [messi5.jpg]=1d570e49654e84c7a943918537bd9e5e1ef82920152e147c834006e235be97c9
  [HappyFish.jpg]=ade5b67347d7f89b1539c93843f3f7178782a7e34eb1fe586f4a785c3e60a432
  [baboon.jpg]=1a1dd18d78eec44420af3b0b7f08ee3d41c982916cae3ce203d7ff35d754cc0f
  [squirrel_cls.jpg]=20bb6e8ae96918a36c9886b6d48e54eedeb3948591e1485c206bc1dc60c8dc8b
  [starry_night.jpg]=accda7a19a90f22a4a922fdc8c230167d7abf5f80882171e2cee125c5f12481d
  [fruits.jpg]=9c031d80a1c52da5eca790db896baffec6a7e52bf786cdb7bbfca5c7f880e6a1
  [butterfly.jpg]=34a99716b78ded10eae87b4880de739d3e68cc7dd1a96812bb28f469d5eeaea8
  [building.jpg]=742a1baad62ac82e91e718e77eedf7e85c2eddc4badfb8c87c6cbc86c45a8b07
  [home.jpg]=23b8cf46a1965d0ec33459b875aed43187802834db49e0daa9fa2cc842e9d8d2
  [hubble_deep_field.jpg]=3a19c5dd8a927a9334bb1229a6d63711b1c0c767fb27e2286e7c84a3e2c2f5f4
  [motorcycle_left.png]=db18e9c4157617403c3537a6ba355dfeafe9a7eabb6b9b94cb33f6525dd49179
  [retina.jpg]=38a07f36f27f095e818aea7b96d34202c05176d30253c66733f2e00379e9e0e6
  [ihc.png]=f8dd1aa387ddd1f49d8ad13b50921b237df8e9b262606d258770687b0ef93cef
)

matches() { [ -f "$1" ] && [ "$(sha256sum "$1" | cut -d' ' -f1)" = "${sha256[$(basename "$1")]}" ]; }

fetched=1
for p in "${opencv[@]:2}" "${skimage[@]:2}"; do matches "$dir/$p" || fetched=0; done
((fetched)) && exit 0

work=$(mktemp -d)
trap 'rm -rf "$work"; rm -f "$dir"/.*.part' EXIT
mkdir -p "$dir"
download() {
  (cd "$work" && apt-get download "$1" >"$work/$1.log" 2>&1)
}
fetch() {
  local package=$1 folder=$2
  shift 2
  if ! download "$package"; then
    # A machine whose packages were installed from an image may have no package lists yet.
    if ! { [ "$(id -u)" = 0 ] && apt-get update -qq >/dev/null 2>&1 && download "$package"; }; then
      echo "fetch_sample_photos: apt-get download $package failed (is Debian's archive reachable?):" >&2
      tail -3 "$work/$package.log" >&2
      exit 1
    fi
  fi
  local debs=("$work/${package}"_*.deb)
  if [ ${#debs[@]} -ne 1 ] || [ ! -f "${debs[0]}" ]; then
    echo "fetch_sample_photos: apt-get download $package gave no single .deb in $work" >&2
    exit 1
  fi
  local members=()
  for p in "$@"; do members+=("./$folder/$p"); done
  if ! dpkg-deb --fsys-tarfile "${debs[0]}" | tar -x -C "$work" "${members[@]}"; then
    echo "fetch_sample_photos: ${debs[0]##*/} does not hold the photos under /$folder" >&2
    exit 1
  fi
  for p in "$@"; do
    if ! matches "$work/$folder/$p"; then
      echo "fetch_sample_photos: $p from ${debs[0]##*/} is not the photo the tests were written for" \
           "(SHA-256 $(sha256sum "$work/$folder/$p" | cut -d' ' -f1))" >&2
      exit 1
    fi
    cp "$work/$folder/$p" "$dir/.$p.part"
    mv "$dir/.$p.part" "$dir/$p"
  done
  # The licence, where the package has its own copyright file (not a link to another's).
  if dpkg-deb --fsys-tarfile "${debs[0]}" | tar -x -C "$work" "./usr/share/doc/$package/copyright" 2>/dev/null &&
     [ -f "$work/usr/share/doc/$package/copyright" ]; then
    cp "$work/usr/share/doc/$package/copyright" "$dir/.$package.copyright.part"
    mv "$dir/.$package.copyright.part" "$dir/$package.copyright"
  fi
  rm -f "${debs[0]}"
}
fetch "${opencv[@]}"
fetch "${skimage[@]}"
echo "fetch_sample_photos: $(( ${#opencv[@]} + ${#skimage[@]} - 4 )) photos in $dir" >&2
