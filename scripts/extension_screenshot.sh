#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A screenshot of the matfarm panel in a real Blender window (docs/blender-panel.png).
#   scripts/extension_screenshot.sh URL TOKEN PHOTO OUT.png [WAIT_S]
# Needs Blender, Xvfb and xdotool (apt-get install blender xvfb xdotool) and a running
# matfarm server. Debian's Blender is 3.4.1, older than the extension system (4.2): the
# extension is loaded there as a plain add-on (the same files plus a bl_info).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
url="$1" token="$2" photo="$3" out="$4" wait="${5:-60}"
scripts="$(mktemp -d)"
trap 'rm -rf "$scripts"' EXIT
mkdir -p "$scripts/addons"
cp -r "$here/blender_extension" "$scripts/addons/matfarm"
echo 'bl_info = {"name": "matfarm", "blender": (3, 4, 0), "category": "Material"}' \
    >> "$scripts/addons/matfarm/__init__.py"
cat > "$scripts/run.sh" <<INNER
#!/usr/bin/env bash
BLENDER_USER_SCRIPTS="$scripts" blender --factory-startup \
    --python "$here/scripts/extension_screenshot.py" -- "$url" "$token" "$photo" "$out" "$wait" &
sleep 3; xdotool mousemove 200 300 click 1; sleep 1; xdotool key Escape  # the splash screen
sleep 4; xdotool mousemove 1308 291; sleep 1; xdotool click 1; sleep 1  # the matfarm tab
xdotool mousemove 500 700
wait
INNER
chmod +x "$scripts/run.sh"
xvfb-run -a -s "-screen 0 1600x1000x24" "$scripts/run.sh"
