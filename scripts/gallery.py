#!/usr/bin/env python3
"""Regenerates docs/gallery.md and its pictures under docs/gallery/ from the lecture's scenes.

    scripts/gallery.py [SHARED_SCENES]     (e.g. ../shared/scenes; without it, no SPD section)

Uses build/eclair (ECLAIR_BINARY overrides it); beauty images come from the default backend
(ECLAIR_GALLERY_BACKEND=cpu for the CPU reference), layers from the CPU reference. Python's
standard library only: PFM layers are turned into PNGs here, POV-Ray's renders are halved here.
"""
import os
import struct
import subprocess
import sys
import tempfile
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ECLAIR = os.environ.get("ECLAIR_BINARY", os.path.join(ROOT, "build", "eclair"))
BACKEND = os.environ.get("ECLAIR_GALLERY_BACKEND", "vulkan")
OUT = os.path.join(ROOT, "docs", "gallery")
SCRATCH = tempfile.mkdtemp(prefix="eclair-gallery-")

# One picture per concept of the lecture: (file stem, scene, caption).
CONCEPTS = [
    ("ambient", "features/ambient.json", "Ambient only: `ka·Sd⊙Ia`, flat colour, no light direction."),
    ("diffuse", "features/diffuse.json", "Lambert: `kd·Sd·(N·L)` from two point lights, no shadows."),
    ("specular", "features/specular.json", "Phong `ks·Ss·(V·R)^n` with n growing from left to right."),
    ("fresnel", "features/fresnel.json", "Constant ks (left) against Schlick's `W(θ)` (middle, right)."),
    ("several_lights", "features/shadows.json", "Several lights: two point lights, two shadows per object."),
    ("area_light", "features/area_light.json", "An area light sampled as a grid of point lights: a soft shadow."),
    ("attenuation", "features/attenuation.json", "Light attenuation `f(d) = min(1, 1/(a0 + a1·d + a2·d²))`."),
    ("colours", "features/colours.json", "RGB: per-channel Sd, Ss and light colours."),
    ("shadows", "features/shadows.json", "Hard shadows: one shadow ray per light."),
    ("transparent_shadows", "features/transparent_shadows.json", "Filtered shadows: light through kt·Sd of each crossing."),
    ("reflection", "features/reflection.json", "Mirror reflection `kr·I_refl`, depth 4."),
    ("refraction", "features/refraction.json", "Refraction by Snell's law at three indices."),
    ("total_internal_reflection", "features/total_internal_reflection.json",
     "Total internal reflection: seen from under water, the surface mirrors beyond the critical angle."),
    ("ray_attenuation", "features/ray_attenuation.json", "Child rays attenuated with the distance they travel."),
]

TERM_LAYERS = ["ambient", "diffuse", "specular", "reflection", "refraction", "background"]
EXTRA_LAYERS = ["depth", "normal", "albedo", "samples"]
EXPLAINED = ("showcase.json", 80, 200)  # a pixel on the ruby sphere: reflection, refraction, four lights


def eclair(*args):
    subprocess.run([ECLAIR, *args], check=True, stdout=subprocess.PIPE)


def eclair_text(*args):
    return subprocess.run([ECLAIR, *args], check=True, stdout=subprocess.PIPE, text=True, cwd=ROOT).stdout


def scene(path):
    return os.path.join(ROOT, "scenes", path)


def read_pfm(path):
    with open(path, "rb") as f:
        data = f.read()
    header = []
    pos = 0
    while len(header) < 4:  # "PF", "W H", scale, one per line
        end = data.index(b"\n", pos)
        header.extend(data[pos:end].split())
        pos = end + 1
    width, height, scale = int(header[1]), int(header[2]), float(header[3])
    fmt = ("<" if scale < 0 else ">") + "f" * (3 * width * height)
    floats = struct.unpack(fmt, data[pos:pos + 12 * width * height])
    rows = [floats[3 * width * y:3 * width * (y + 1)] for y in range(height)]
    rows.reverse()  # PFM is bottom row first
    return width, height, [[rows[y][3 * x:3 * x + 3] for x in range(width)] for y in range(height)]


def srgb(v):
    v = min(max(v, 0.0), 1.0)
    return 12.92 * v if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055


def write_png(path, width, height, pixels):
    """pixels: rows of (r, g, b) display values in [0, 1]."""
    raw = bytearray()
    for row in pixels:
        raw.append(0)
        for r, g, b in row:
            raw.extend(int(round(min(max(c, 0.0), 1.0) * 255)) for c in (r, g, b))

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def read_png_rgb8(path):
    """An 8-bit RGB or RGBA, non-interlaced PNG (POV-Ray's renders): rows of (r, g, b) in [0, 1]."""
    with open(path, "rb") as f:
        data = f.read()
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour not in (2, 6) or interlace:
                raise SystemExit(f"{path}: only 8-bit RGB(A) non-interlaced PNG is read here")
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    bpp = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = previous[i]
            c = previous[i - bpp] if i >= bpp else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([(line[bpp * x] / 255, line[bpp * x + 1] / 255, line[bpp * x + 2] / 255) for x in range(width)])
        previous = line
    return width, height, rows


def halve(width, height, rows):
    out = []
    for y in range(0, height - 1, 2):
        out.append([tuple(sum(rows[y + dy][x + dx][k] for dy in (0, 1) for dx in (0, 1)) / 4 for k in range(3))
                    for x in range(0, width - 1, 2)])
    return width // 2, height // 2, out


def layer_png(pfm, png, layer, largest=None):
    """A layer's PFM as a PNG: terms and albedo sRGB-encoded, normals mapped from [-1, 1], depth and
    samples scaled by their largest value."""
    width, height, rows = read_pfm(pfm)
    if layer in ("depth", "samples"):
        largest = largest or max(max(p[0] for p in row) for row in rows) or 1.0
        rows = [[(p[0] / largest,) * 3 for p in row] for row in rows]
    elif layer == "normal":
        rows = [[tuple(0.5 + 0.5 * c for c in p) for p in row] for row in rows]
    else:
        rows = [[tuple(srgb(c) for c in p) for p in row] for row in rows]
    write_png(png, width, height, rows)


def main():
    shared = sys.argv[1] if len(sys.argv) > 1 else None
    os.makedirs(OUT, exist_ok=True)
    md = ["# Gallery: the lecture made visible", "",
          "Generated by `scripts/gallery.py [SHARED_SCENES]` (the `eclair` binary of `build/`); every picture is "
          f"a render of a scene in `scenes/` on the {BACKEND} backend unless its caption says otherwise. "
          "See [the README](../README.md) for the commands.", "", "## One concept, one picture", "",
          "| picture | concept | scene |", "|---|---|---|"]
    for stem, path, caption in CONCEPTS:
        eclair("render", scene(path), "--backend", BACKEND, "--quiet", "-o", os.path.join(OUT, stem + ".png"))
        md.append(f"| ![{stem}](gallery/{stem}.png) | {caption} | `scenes/{path}` |")

    md += ["", "## The ray tree's depth, 0 to 5", "",
           "`scenes/features/ray_tree_depth.json` rendered with `--max-depth D`: each level adds one more "
           "bounce between the mirrors.", ""]
    cells = []
    for depth in range(6):
        name = f"depth_{depth}.png"
        eclair("render", scene("features/ray_tree_depth.json"), "--backend", BACKEND, "--quiet", "--max-depth",
               str(depth), "-o", os.path.join(OUT, name))
        cells.append(f"![depth {depth}](gallery/{name})")
    md += ["| " + " | ".join(f"depth {d}" for d in range(6)) + " |", "|" + "---|" * 6, "| " + " | ".join(cells) + " |"]

    # Antialiasing: uniform 16 spp against adaptive, with the samples each pixel got.
    size = ["--width", "160", "--height", "120"]
    eclair("render", scene("showcase.json"), *size, "--backend", BACKEND, "--quiet", "--aa", "uniform", "--spp", "16",
           "-o", os.path.join(OUT, "aa_uniform.png"))
    adaptive = os.path.join(SCRATCH, "adaptive.pfm")
    eclair("render", scene("showcase.json"), *size, "--backend", "cpu", "--quiet", "--aa", "adaptive", "--aov", "samples",
           "-o", adaptive)
    eclair("render", scene("showcase.json"), *size, "--backend", BACKEND, "--quiet", "--aa", "adaptive",
           "-o", os.path.join(OUT, "aa_adaptive.png"))
    layer_png(os.path.join(SCRATCH, "adaptive.samples.pfm"), os.path.join(OUT, "aa_samples.png"), "samples")
    md += ["", "## Uniform against adaptive antialiasing", "",
           "The showcase at 160 × 120: uniform 16 samples per pixel, adaptive (2 → 8 → 32, the default), and the "
           "samples each pixel got under adaptive (`--aov samples`, black 0, white 32): refinement goes to edges, "
           "shadow boundaries and what the glass bends.", "",
           "| uniform 16 spp | adaptive | samples per pixel (adaptive) |", "|---|---|---|",
           "| ![uniform](gallery/aa_uniform.png) | ![adaptive](gallery/aa_adaptive.png) | "
           "![samples](gallery/aa_samples.png) |"]

    # The showcase's layers, from the CPU reference.
    beauty = os.path.join(SCRATCH, "showcase.pfm")
    eclair("render", scene("showcase.json"), *size, "--backend", "cpu", "--quiet", "--aov",
           ",".join(TERM_LAYERS + EXTRA_LAYERS), "-o", beauty)
    eclair("render", scene("showcase.json"), *size, "--backend", "cpu", "--quiet",
           "-o", os.path.join(OUT, "layers_beauty.png"))
    for layer in TERM_LAYERS + EXTRA_LAYERS:
        layer_png(os.path.join(SCRATCH, f"showcase.{layer}.pfm"), os.path.join(OUT, f"layers_{layer}.png"), layer,
                  32.0 if layer == "samples" else None)
    md += ["", "## The showcase split into its terms", "",
           "`eclair render scenes/showcase.json --backend cpu --aov " + ",".join(TERM_LAYERS + EXTRA_LAYERS) +
           " -o showcase.pfm`: the six term layers add up to the image, pixel by pixel (each sample's terms "
           "scaled as its clamp to [0, 1] scaled it). Depth is scaled to its largest value, normals mapped from "
           "[-1, 1], samples over 32.", "",
           "| image | ambient | diffuse | specular |", "|---|---|---|---|",
           "| ![beauty](gallery/layers_beauty.png) | ![ambient](gallery/layers_ambient.png) | "
           "![diffuse](gallery/layers_diffuse.png) | ![specular](gallery/layers_specular.png) |",
           "| **reflection** | **refraction** | **background** | **depth** |",
           "| ![reflection](gallery/layers_reflection.png) | ![refraction](gallery/layers_refraction.png) | "
           "![background](gallery/layers_background.png) | ![depth](gallery/layers_depth.png) |",
           "| **normal** | **albedo** | **samples** | |",
           "| ![normal](gallery/layers_normal.png) | ![albedo](gallery/layers_albedo.png) | "
           "![samples](gallery/layers_samples.png) | |"]

    # One pixel explained.
    path, x, y = EXPLAINED
    text = eclair_text("explain", os.path.join("scenes", path), "--pixel", f"{x},{y}", "--svg",
                       os.path.join(OUT, "explain.svg"))
    md += ["", "## One pixel explained", "",
           f"`eclair explain scenes/{path} --pixel {x},{y} --svg explain.svg`: the pixel centre's ray tree from the "
           "CPU reference, every term of every node.", "", "![the ray tree](gallery/explain.svg)", "", "```", text.rstrip(),
           "```"]

    if shared:
        spd = os.path.join(shared, "spd")
        renders = os.path.join(spd, "povray-renders")
        names = sorted(f[:-4] for f in os.listdir(spd) if f.endswith(".nff"))
        md += ["", "## The SPD scenes beside POV-Ray", "",
               "Eric Haines' Standard Procedural Databases rendered by Eclair at 256 × 256 and by POV-Ray (its "
               "renders, without antialiasing, halved from 512 × 512 here). Known differences: "
               "[docs/scene-format.md](scene-format.md).", "", "| scene | Eclair | POV-Ray |", "|---|---|---|"]
        for name in names:
            eclair("render", os.path.join(spd, name + ".nff"), "--backend", BACKEND, "--quiet", "--width", "256",
                   "--height", "256", "-o", os.path.join(OUT, f"spd_{name}.png"))
            pov = os.path.join(renders, name + "-noaa.png")
            if os.path.exists(pov):
                write_png(os.path.join(OUT, f"spd_{name}_povray.png"), *halve(*read_png_rgb8(pov)))
                md.append(f"| {name} | ![{name}](gallery/spd_{name}.png) | ![POV-Ray](gallery/spd_{name}_povray.png) |")
            else:
                md.append(f"| {name} | ![{name}](gallery/spd_{name}.png) | (no POV-Ray render) |")

    with open(os.path.join(ROOT, "docs", "gallery.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    total = sum(os.path.getsize(os.path.join(OUT, f)) for f in os.listdir(OUT))
    print(f"gallery: docs/gallery.md and {len(os.listdir(OUT))} files in docs/gallery/, {total / 1e6:.2f} MB")


if __name__ == "__main__":
    main()
