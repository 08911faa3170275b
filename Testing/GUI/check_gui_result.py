"""Checks what gui_remesh.py, gui_load_state.py or gui_properties.py left behind (plain Python 3,
standard library only).

    python3 check_gui_result.py OUTPUT_DIR SAMPLES [remesh|state|properties]

remesh (gui_remesh.py, the default):
- result.json: the script finished ("status": "ok"), the file was opened by the plugin's
  OFF Reader, and the KappaCVT Remesh is homeomorphic to the input with no non-manifold
  face (errors 0), has about SAMPLES vertices and a SegmentId cell array;
state (gui_load_state.py):
- result.json: the reader reads the replacement mesh, one layout of three render views,
  each showing one KappaCVT Remesh with its own method; the kappa-CVT one is homeomorphic
  with no error;
remesh and state:
- screenshot.png: has the requested size and is not blank: the luminance varies (standard
  deviation), a good part of the pixels differ from the background, and there are many
  colours (segments, shading, edges);
properties (gui_properties.py; the widget checks are gui_properties.xml's, played by paraview):
- result.json: the mesh was opened by the OFF Reader and segmented (LFS and JunctionValence
  point arrays), and Segment Stitcher's Surface input accepts the Segments output only,
  not the Boundaries, the mesh or the LFS Estimate output.
"""
import json
import os
import struct
import sys
import zlib


def read_png(path):
    """(width, height, channels, rows of bytes) of an 8-bit, non-interlaced RGB/RGBA PNG."""
    with open(path, "rb") as f:
        blob = f.read()
    if blob[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG file")
    pos, idat, header = 8, [], None
    while pos < len(blob):
        (length,) = struct.unpack(">I", blob[pos:pos + 4])
        kind = blob[pos + 4:pos + 8]
        chunk = blob[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"IDAT":
            idat.append(chunk)
        elif kind == b"IEND":
            break
    width, height, depth, colour, _, _, interlace = header
    channels = {2: 3, 6: 4}.get(colour)
    if depth != 8 or channels is None or interlace:
        raise ValueError(f"{path}: only 8-bit RGB/RGBA non-interlaced PNGs are handled")
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if kind == 1:
            for i in range(channels, stride):
                line[i] = (line[i] + line[i - channels]) & 255
        elif kind == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif kind == 3:
            for i in range(stride):
                left = line[i - channels] if i >= channels else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif kind == 4:
            for i in range(stride):
                a = line[i - channels] if i >= channels else 0
                b = prev[i]
                c = prev[i - channels] if i >= channels else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 255
        rows.append(line)
        prev = line
    return width, height, channels, rows


def image_statistics(path):
    width, height, channels, rows = read_png(path)
    counts = {}
    total = 0.0
    total2 = 0.0
    for line in rows:
        for x in range(0, width * channels, channels):
            rgb = (line[x], line[x + 1], line[x + 2])
            counts[rgb] = counts.get(rgb, 0) + 1
            lum = 0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2]
            total += lum
            total2 += lum * lum
    n = width * height
    mean = total / n
    background = max(counts, key=counts.get)
    return {
        "width": width,
        "height": height,
        "luminance_std": max(0.0, total2 / n - mean * mean) ** 0.5,
        "foreground_fraction": 1.0 - counts[background] / n,
        "colours": len(counts),
    }


def check_remesh(result, samples, check):
    fd = result["field_data"]
    check(result["reader"] == "OFFReader", f"File > Open picked the plugin's OFF Reader ({result['reader']})")
    check(fd.get("Homeomorphic") == 1, f"Homeomorphic = 1 ({fd.get('Homeomorphic')})")
    check(fd.get("errors") == 0, f"errors = 0 ({fd.get('errors')})")
    check(fd.get("NonManifoldEdges") == 0 and fd.get("NonManifoldVertices") == 0,
          f"no non-manifold edge or vertex ({fd.get('NonManifoldEdges')}, {fd.get('NonManifoldVertices')})")
    check(abs(result["points"] - samples) <= 0.2 * samples,
          f"about {samples} vertices ({result['points']})")
    check("SegmentId" in result["cell_arrays"], f"SegmentId cell array ({result['cell_arrays']})")
    check(fd.get("NumberOfSegments", 0) >= 1, f"NumberOfSegments >= 1 ({fd.get('NumberOfSegments')})")
    check(0 < fd.get("H_mean", 1) < 0.01, f"0 < H_mean < 0.01 ({fd.get('H_mean')})")


def main():
    out_dir, samples = sys.argv[1], int(sys.argv[2])
    mode = sys.argv[3] if len(sys.argv) > 3 else "remesh"
    failures = []

    def check(ok, what):
        print(("ok    " if ok else "FAIL  ") + what)
        if not ok:
            failures.append(what)

    path = os.path.join(out_dir, "result.json")
    if not os.path.isfile(path):
        print(f"FAIL  {path} missing: the GUI did not run the script")
        return 1
    with open(path) as f:
        result = json.load(f)
    if result.get("status") != "ok":
        print(f"FAIL  the script inside ParaView failed:\n{result.get('traceback', result)}")
        return 1
    if mode == "properties":
        check(result["reader"] == "OFFReader", f"File > Open picked the plugin's OFF Reader ({result['reader']})")
        check({"LFS", "JunctionValence"} <= set(result["point_arrays"]),
              f"the segmented mesh has LFS and JunctionValence ({result['point_arrays']})")
        want = {"mesh": False, "LFS Estimate": False, "Segments": True, "Boundaries": False}
        check(result["surface_accepts"] == want,
              f"Segment Stitcher's Surface accepts the Segments output only ({result['surface_accepts']})")
        print(f"{len(failures)} failed")
        return 1 if failures else 0
    if mode == "state":
        views = result["views"]
        check(result["layouts"] == 1 and len(views) == 3 and all(v["type"] == "RenderView" for v in views),
              f"one layout of three render views ({[v['type'] for v in views]})")
        methods = sorted(v.get("method", "?") for v in views)
        check(methods == ["KappaCVT", "LFS CVT", "Uniform CVT"], f"one method per view ({methods})")
        kappa = [v for v in views if v.get("method") == "KappaCVT"]
        check(len(kappa) == 1 and kappa[0]["Homeomorphic"] == 1 and kappa[0]["errors"] == 0,
              f"the KappaCVT view's remesh is homeomorphic, no error ({kappa})")
    else:
        check_remesh(result, samples, check)
    shot = os.path.join(out_dir, "screenshot.png")
    if not os.path.isfile(shot):
        check(False, f"{shot} exists")
    else:
        stats = image_statistics(shot)
        print("      screenshot", json.dumps(stats))
        check([stats["width"], stats["height"]] == result["resolution"],
              f"screenshot is {result['resolution']}")
        check(stats["luminance_std"] > 8, "screenshot luminance standard deviation > 8 (not blank)")
        check(stats["foreground_fraction"] > 0.05, "more than 5% of the pixels are not background")
        check(stats["colours"] > 50, "more than 50 distinct colours")
    print(f"{len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
