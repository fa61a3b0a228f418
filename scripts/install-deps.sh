#!/usr/bin/env bash
# Installs the Debian 12 packages Éclat needs to build, render and test.
# Idempotent: asks dpkg first and runs `apt-get update` only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libtinygltf-dev libglm-dev libglfw3-dev libopenimageio-dev openimageio-tools
  libspng-dev libturbojpeg0-dev
  libdeflate-dev  # optional: inflates plain PNGs (goldens, most textures) ~3x faster than zlib, same pixels
  libdraco-dev nlohmann-json3-dev libimgui-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libegl-dev libgl-dev libepoxy-dev libgl1-mesa-dri libegl-mesa0
  xvfb xauth fonts-dejavu-core
  python3-jsonschema  # schema.validate: scenes and pipelines against scenes/schema/ (skipped without it)
  # cli.confine traces every open() to prove a file outside the project is never opened.
  strace
  # cli.snapshot_runner reads --json with jq and the JUnit file with xmllint; cli.snapshot_report
  # opens the HTML report in headless chromium (and skips when it is absent).
  jq libxml2-utils chromium
  # eclat-editor's scripted mouse/drag/key ops send real X events through XTEST (docs/editor.md, "Input").
  libxtst-dev
  # --tonemap filmic: OpenColorIO's headers for the OIIO module (OIIO links the library already)
  # and Blender's own OCIO config with its Filmic LUTs (docs/gltf.md, "Exposure and tone mapping").
  libopencolorio-dev blender-data
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
