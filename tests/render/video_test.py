#!/usr/bin/python3
"""ctest VideoOutputs: `swarmbox render DIR --video FILE.mp4|FILE.gif`, checked by other readers.

Runs paper/fig7 (160 s) and renders it at 40x speed and 10 fps: 41 frames, 4.1 s. The MP4 is
read back by ffprobe and ffmpeg (ffmpeg package): H.264, the size asked for, 41 frames, 4.1 s,
first and last frames different. The GIF is read by ffprobe and by the small GIF block reader
below (independent of giflib and ffmpeg): GIF89a, the size, 41 frames, delays adding up to
4.1 s, looping, first and last frames different. Bad names are input errors (exit 2); on a
terminal a progress bar is drawn, and -q prints nothing.

usage: video_test.py SWARMBOX_EXE. Exit 77 (skipped) without ffprobe, except under CI=true.
"""
import hashlib
import json
import os
import shlex
import shutil
import subprocess
import sys
import tempfile

SKIP = 77


def check(condition, message):
    if not condition:
        print("FAIL: " + message)
        sys.exit(1)
    print("ok: " + message)


def ffprobe(path):
    out = subprocess.run(
        ["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
         "stream=codec_name,width,height,nb_read_frames,pix_fmt:format=duration", "-of", "json",
         path], check=True, capture_output=True, text=True).stdout
    info = json.loads(out)
    stream = info["streams"][0]
    return stream, float(info["format"]["duration"])


def frame_hashes(path):
    """MD5 of every decoded frame (ffmpeg's framemd5 muxer), in order."""
    out = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-f", "framemd5", "-"],
                         check=True, capture_output=True, text=True).stdout
    return [line.split(",")[-1].strip() for line in out.splitlines()
            if line and not line.startswith("#")]


def read_gif(path):
    """Walks a GIF's blocks: (version, width, height, frames, delays in cs, loops,
    hashes of each frame's image data)."""
    data = open(path, "rb").read()
    version = data[:6].decode("ascii")
    width, height = int.from_bytes(data[6:8], "little"), int.from_bytes(data[8:10], "little")
    flags = data[10]
    at = 13 + (3 * (2 << (flags & 7)) if flags & 0x80 else 0)
    frames, delays, loops, hashes = 0, [], False, []

    def sub_blocks(at):
        chunks = []
        while data[at] != 0:
            chunks.append(data[at + 1:at + 1 + data[at]])
            at += 1 + data[at]
        return at + 1, b"".join(chunks)

    while at < len(data):
        block = data[at]
        if block == 0x3B:  # trailer
            break
        if block == 0x21:  # extension
            label = data[at + 1]
            at, body = sub_blocks(at + 2)
            if label == 0xF9:
                delays.append(int.from_bytes(body[1:3], "little"))
            if label == 0xFF and body.startswith(b"NETSCAPE2.0"):
                loops = True
        elif block == 0x2C:  # image descriptor
            frames += 1
            local = data[at + 9]
            at += 10 + (3 * (2 << (local & 7)) if local & 0x80 else 0)
            at += 1  # LZW minimum code size
            at, body = sub_blocks(at)
            hashes.append(hashlib.md5(body).hexdigest())
        else:
            raise ValueError(f"unexpected GIF block 0x{block:02x} at {at}")
    return version, width, height, frames, delays, loops, hashes


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    swarmbox = sys.argv[1]
    if shutil.which("ffprobe") is None or shutil.which("ffmpeg") is None:
        if os.environ.get("CI") == "true":
            print("FAIL: ffprobe/ffmpeg not found (CI=true: scripts/install-deps.sh installs ffmpeg)")
            return 1
        print("SKIP: ffprobe/ffmpeg not found (Debian package ffmpeg)")
        return SKIP
    work = tempfile.mkdtemp(prefix="swarmbox-video-")
    try:
        run_dir = os.path.join(work, "fig7")
        subprocess.run([swarmbox, "run", "paper/fig7", "-o", run_dir, "-q", "--no-png"],
                       check=True)
        common = ["--speed", "40", "--fps", "10", "--width", "480", "--height", "270"]

        mp4 = os.path.join(work, "fig7.mp4")
        result = subprocess.run([swarmbox, "render", run_dir, "--video", mp4] + common,
                                capture_output=True, text=True)
        print(result.stdout + result.stderr)
        check(result.returncode == 0, "render --video fig7.mp4 succeeds")
        check(result.stdout.startswith("wrote " + mp4 + " (41 frames"), "it says what it wrote")
        check(not os.path.exists(os.path.join(run_dir, "trajectory.png")),
              "--video alone writes no PNG")
        with open(mp4, "rb") as f:
            head = f.read()
        check(0 <= head.find(b"moov") < head.find(b"mdat"),
              "the MP4's index comes first (plays while it downloads)")
        stream, duration = ffprobe(mp4)
        check(stream["codec_name"] == "h264" and stream["pix_fmt"] == "yuv420p",
              f"ffprobe: H.264 yuv420p ({stream['codec_name']} {stream['pix_fmt']})")
        check((stream["width"], stream["height"]) == (480, 270), "ffprobe: 480 x 270")
        check(int(stream["nb_read_frames"]) == 41, f"ffprobe: 41 frames ({stream['nb_read_frames']})")
        check(abs(duration - 4.1) < 0.05, f"ffprobe: 4.1 s ({duration})")
        hashes = frame_hashes(mp4)
        check(len(hashes) == 41 and hashes[0] != hashes[-1], "ffmpeg: the first and last frames differ")
        check(len(set(hashes)) > 30, f"ffmpeg: the frames change ({len(set(hashes))} distinct)")

        gif = os.path.join(work, "fig7.gif")
        result = subprocess.run([swarmbox, "render", run_dir, "--video", gif, "-q"] + common,
                                capture_output=True, text=True)
        check(result.returncode == 0 and result.stdout == "" and result.stderr == "",
              "render --video fig7.gif -q succeeds silently")
        version, width, height, frames, delays, loops, gif_hashes = read_gif(gif)
        check(version == "GIF89a" and (width, height) == (480, 270), "GIF89a, 480 x 270")
        check(frames == 41, f"41 GIF frames ({frames})")
        check(sum(delays) == 410, f"the frame delays add up to 4.1 s ({sum(delays)} cs)")
        check(loops, "the GIF loops")
        check(gif_hashes[0] != gif_hashes[-1], "the first and last GIF frames differ")
        stream, duration = ffprobe(gif)
        check(stream["codec_name"] == "gif" and int(stream["nb_read_frames"]) == 41 and
              (stream["width"], stream["height"]) == (480, 270),
              "ffprobe reads the GIF: 41 frames of 480 x 270")
        decoded = frame_hashes(gif)
        check(decoded[0] != decoded[-1], "ffmpeg: the first and last decoded GIF frames differ")
        check(oct(os.stat(gif).st_mode & 0o777) == oct(0o666 & ~current_umask()),
              "the GIF has the usual permissions")

        # On a terminal (script(1) gives the command one) a progress bar is drawn, not under -q.
        if shutil.which("script"):
            for quiet in (False, True):
                command = [swarmbox, "render", run_dir, "--video", os.path.join(work, "tty.gif")]
                command += common + (["-q"] if quiet else [])
                result = subprocess.run(["script", "-qec", shlex.join(command), "/dev/null"],
                                        capture_output=True)
                bar = b"video [" in result.stdout and b"100.0%" in result.stdout
                check(result.returncode == 0 and bar != quiet,
                      "a progress bar on a terminal" + (", none under -q" if quiet else ""))
        for bad, why in (("fig7.avi", ".avi"), ("fig7", "no extension")):
            result = subprocess.run([swarmbox, "render", run_dir, "--video", os.path.join(work, bad)],
                                    capture_output=True, text=True)
            check(result.returncode == 2 and "must end in .mp4 (H.264) or .gif" in result.stderr,
                  f"--video {bad} is an input error ({why})")
        result = subprocess.run([swarmbox, "render", run_dir, "--video", gif, "--fps", "60"],
                                capture_output=True, text=True)
        check(result.returncode == 2 and "at most 50" in result.stderr,
              "a GIF faster than 50 fps is an input error")
        missing = os.path.join(work, "no-such-folder", "x.mp4")
        result = subprocess.run([swarmbox, "render", run_dir, "--video", missing],
                                capture_output=True, text=True)
        check(result.returncode == 1 and "does not exist" in result.stderr,
              "a video in a missing folder fails with exit 1 and says why")
        leftovers = [name for name in os.listdir(work) if name.startswith(".")]
        check(not leftovers, f"no temporary files are left behind ({leftovers})")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print("passed")
    return 0


def current_umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


if __name__ == "__main__":
    sys.exit(main())
