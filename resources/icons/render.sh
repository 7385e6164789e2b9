#!/usr/bin/env bash
# Renders gaitlab.svg to the PNG sizes the hicolor theme and the window use (needs
# librsvg2-bin). Run after editing the SVG and commit the PNGs with it.
set -euo pipefail
cd "$(dirname "$0")"
for size in 16 22 24 32 48 64 128 256; do
    rsvg-convert -w "$size" -h "$size" gaitlab.svg -o "gaitlab-$size.png"
done
