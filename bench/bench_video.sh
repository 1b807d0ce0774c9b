#!/bin/sh
# A talk's video: 10 s at 60 frames a second, 1280 x 720, a road of six
# rows (150 steps, 4 images a step: 601 frames), drawn by OSMesa on two
# threads, as MP4 (H.264), WebM (VP9) and, as the baseline in the same run,
# the GIF of the same animation (50 fps, GIF's nearest rate).  The target:
# the MP4 in under 10 s on two cores.  Then the same 601 images as PNG
# frames, against Debian's ffmpeg decoding our MP4 and writing them as
# PNGs (the issue's baseline; the row is left out where ffmpeg is not
# installed).  Prints figures; passes or fails nothing.
#   bench_video.sh JAMSCOPE
set -eu
jamscope=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
road="--model road2d --init random:rho=0.3,seed=2 -N 200 -K 6 --steps 150 --substeps 4"
road="$road --size 1280x720"
run() { # NAME FPS: wall seconds and bytes of one animation into NAME
    start=$(date +%s.%N)
    "$jamscope" animate $road --fps "$2" -o "$dir/$1" 2>/dev/null
    end=$(date +%s.%N)
    echo "$start $end $(wc -c < "$dir/$1")" | awk '{ printf "%.2f s, %.1f MB", $2 - $1, $3 / 1e6 }'
}
gif=$(run talk.gif 50)
mp4=$(run talk.mp4 60)
webm=$(run talk.webm 60)
echo "601 frames of 1280 x 720 (a 6-row road, 10 s at 60 fps):"
echo "  GIF (50 fps, the baseline): $gif"
echo "  MP4 (H.264, 60 fps):        $mp4"
echo "  WebM (VP9, 60 fps):         $webm"
echo "$gif $mp4" | awk '{ printf "  MP4 / GIF time: %.2fx; size: %.2fx\n", $5 / $1, $7 / $3 }'
frames() { # DIR [OPTIONS]: wall seconds and bytes of the PNG frames into DIR
    d=$1
    shift
    mkdir -p "$dir/$d"
    start=$(date +%s.%N)
    "$jamscope" animate $road --fps 60 "$@" -o "$dir/$d/%05d.png" 2>/dev/null
    end=$(date +%s.%N)
    echo "$start $end $(cat "$dir/$d"/*.png | wc -c)" | awk '{ printf "%.2f s, %.1f MB", $2 - $1, $3 / 1e6 }'
}
png=$(frames png)
png9=$(frames png9 --png-level 9)
echo "  PNG frames (601 files, level 3): $png"
echo "  PNG frames, --png-level 9:       $png9"
if command -v ffmpeg > /dev/null; then
    mkdir -p "$dir/ff"
    start=$(date +%s.%N)
    ffmpeg -loglevel error -i "$dir/talk.mp4" "$dir/ff/%05d.png"
    end=$(date +%s.%N)
    ff=$(echo "$start $end $(cat "$dir/ff"/*.png | wc -c)" | awk '{ printf "%.2f s, %.1f MB", $2 - $1, $3 / 1e6 }')
    echo "  ffmpeg, MP4 decoded to PNGs:     $ff"
    echo "$png $ff" | awk '{ printf "  PNG frames / ffmpeg time: %.2fx; size: %.2fx\n", $1 / $5, $3 / $7 }'
fi
