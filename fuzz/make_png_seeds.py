#!/usr/bin/env python3
"""Writes small PNG seed files for the png fuzz target into fuzz/corpus/png/ (one per colour
type, bit depth and interlacing, some with tRNS), so that the fuzzer starts from every path
of the reader rather than from the single RGBA format our own writer makes."""
import os
import struct
import sys
import zlib


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def adam7_passes(width, height):
    starts = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)]
    for x0, y0, dx, dy in starts:
        xs = list(range(x0, width, dx))
        ys = list(range(y0, height, dy))
        if xs and ys:
            yield xs, ys


def pack_row(samples, bit_depth):
    if bit_depth == 16:
        return b"".join(struct.pack(">H", s) for s in samples)
    if bit_depth == 8:
        return bytes(samples)
    out, acc, nbits = bytearray(), 0, 0
    for s in samples:
        acc = (acc << bit_depth) | s
        nbits += bit_depth
        if nbits == 8:
            out.append(acc)
            acc, nbits = 0, 0
    if nbits:
        out.append(acc << (8 - nbits))
    return bytes(out)


def make_png(width, height, color_type, bit_depth, interlace, extra_chunks=b"", filter_type=0):
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[color_type]
    top = (1 << bit_depth) - 1

    def samples(x, y):
        return [((x * 7 + y * 13 + c * 5) * 37) % (top + 1) for c in range(channels)]

    raw = bytearray()
    if interlace:
        regions = list(adam7_passes(width, height))
    else:
        regions = [(list(range(width)), list(range(height)))]
    for xs, ys in regions:
        for y in ys:
            row = []
            for x in xs:
                row += samples(x, y)
            raw.append(filter_type)
            raw += pack_row(row, bit_depth)  # filter bytes other than 0 just transform the data
    header = struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, 1 if interlace else 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + extra_chunks +
            chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b""))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "corpus", "png")
    os.makedirs(out, exist_ok=True)
    palette = chunk(b"PLTE", bytes(range(48)))
    seeds = {}
    for depth in (1, 2, 4, 8, 16):
        seeds[f"grey{depth}"] = make_png(5, 3, 0, depth, False)
    seeds["grey8_trns"] = make_png(5, 3, 0, 8, False, chunk(b"tRNS", b"\x00\x25"))
    for depth in (8, 16):
        seeds[f"rgb{depth}"] = make_png(5, 3, 2, depth, False)
        seeds[f"grey_alpha{depth}"] = make_png(5, 3, 4, depth, False)
        seeds[f"rgba{depth}"] = make_png(5, 3, 6, depth, False)
    seeds["rgb8_trns"] = make_png(5, 3, 2, 8, False, chunk(b"tRNS", b"\x00\x25\x00\x4a\x00\x6f"))
    for depth in (1, 2, 4, 8):
        seeds[f"palette{depth}"] = make_png(5, 3, 3, depth, False, palette)
    seeds["palette4_trns"] = make_png(5, 3, 3, 4, False, palette + chunk(b"tRNS", b"\x00\x80\xff"))
    seeds["rgba8_interlaced"] = make_png(11, 9, 6, 8, True)
    seeds["grey1_interlaced"] = make_png(11, 9, 0, 1, True)
    seeds["rgb16_interlaced"] = make_png(11, 9, 2, 16, True)
    seeds["rgba8_paeth"] = make_png(5, 3, 6, 8, False, filter_type=4)
    seeds["rgb8_gamma_text"] = make_png(5, 3, 2, 8, False, chunk(b"gAMA", struct.pack(">I", 45455)) +
                                        chunk(b"tEXt", b"Title\x00seed"))
    for name, data in seeds.items():
        with open(os.path.join(out, name + ".png"), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
