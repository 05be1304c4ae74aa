#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_texture (tests/fuzz/corpus/fuzz_texture/): tiny images made
byte by byte here, so the seeds need no image tool and carry no one else's pictures.
Run from anywhere: python3 tests/fuzz/make_texture_seeds.py"""
import os
import struct
import zlib

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "fuzz_texture")


def png(width, height, color_type, bit_depth, rows, palette=None, interlace=0):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, interlace)
    body = chunk(b"IHDR", ihdr)
    if palette:
        body += chunk(b"PLTE", bytes(palette))
    raw = b"".join(b"\x00" + r for r in rows)  # filter 0 on every row
    body += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    return b"\x89PNG\r\n\x1a\n" + body


def jpeg(width, height, components):
    """A baseline JPEG whose every 8x8 block is flat mid-grey: one Huffman code for DC
    category 0 and one for end-of-block, so each block is the two bits 00."""
    def seg(marker, data):
        return b"\xff" + bytes([marker]) + struct.pack(">H", len(data) + 2) + data
    out = b"\xff\xd8"
    out += seg(0xDB, b"\x00" + bytes([1] * 64))                       # quantisation table 0
    ids = [(1, 0x22 if components == 3 else 0x11), (2, 0x11), (3, 0x11)][:components]
    out += seg(0xC0, struct.pack(">BHHB", 8, height, width, components) +
               b"".join(bytes([i, s, 0]) for i, s in ids))
    one_code = bytes([1] + [0] * 15)                                   # one code of length 1
    out += seg(0xC4, b"\x00" + one_code + b"\x00")                    # DC table 0: category 0
    out += seg(0xC4, b"\x10" + one_code + b"\x00")                    # AC table 0: EOB
    out += seg(0xDA, bytes([components]) + b"".join(bytes([i, 0x00]) for i, _ in ids) + b"\x00\x3f\x00")
    mcu_x = 16 if components == 3 else 8
    mcus = -(-width // mcu_x) * -(-height // mcu_x)
    blocks = mcus * (6 if components == 3 else 1)
    bits = "00" * blocks
    bits += "1" * (-len(bits) % 8)
    data = bytes(int(bits[i:i + 8], 2) for i in range(0, len(bits), 8))
    return out + data.replace(b"\xff", b"\xff\x00") + b"\xff\xd9"


def bmp(width, height):
    pad = b"\x00" * (-(3 * width) % 4)  # rows padded to 4 bytes
    pixels = b"".join(bytes(b for x in range(width) for b in ((x * 40) & 255, (y * 60) & 255, 200)) + pad
                      for y in range(height))
    header = struct.pack("<2sIHHI", b"BM", 54 + len(pixels), 0, 0, 54)
    info = struct.pack("<IiiHHIIiiII", 40, width, height, 1, 24, 0, len(pixels), 2835, 2835, 0, 0)
    return header + info + pixels


def tga(width, height):
    header = struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, width, height, 24, 0)
    return header + bytes((i * 37) & 255 for i in range(width * height * 3))


def main():
    os.makedirs(OUT, exist_ok=True)
    seeds = {
        "rgb_1x1.png": png(1, 1, 2, 8, [b"\x10\x80\xf0"]),
        "rgba_4x3.png": png(4, 3, 6, 8, [bytes((x * 60 + y * 20 + c * 5) & 255 for x in range(4) for c in range(4))
                                         for y in range(3)]),
        "palette_8x8.png": png(8, 8, 3, 4, [bytes([(x * 16 + y) & 0x77 for x in range(4)]) for y in range(8)],
                               palette=[v for i in range(8) for v in (i * 30, 255 - i * 30, 128)]),
        "gray16_2x2.png": png(2, 2, 0, 16, [b"\x00\x00\xff\xff", b"\x80\x00\x12\x34"]),
        "gray_alpha_interlaced_5x5.png": png(5, 5, 4, 8, [], interlace=1),
        "gray_1x1.jpg": jpeg(1, 1, 1),
        "ycbcr_420_17x9.jpg": jpeg(17, 9, 3),
        "bgr_3x2.bmp": bmp(3, 2),
        "rgb_2x2.tga": tga(2, 2),
        "rgb_2x2.ppm": b"P6\n2 2\n255\n" + bytes(range(0, 240, 20)),
        "not_an_image.txt": b"this is not an image\n",
        # issue 16: indices past PLTE (stb_image read its unfilled palette), a short palette
        # used within its colours, no IEND, a bit depth PNG has not, a 0x0 header
        "palette_index_past_plte_4x4.png": png(4, 4, 3, 8, [b"\x00\x01\x01\xc8"] * 4, palette=[255, 0, 0, 0, 255, 0]),
        "palette_short_in_range_4x4.png": png(4, 4, 3, 8, [b"\x00\x01\x01\x00"] * 4, palette=[255, 0, 0, 0, 255, 0]),
        "palette_1bit_one_colour_9x2.png": png(9, 2, 3, 1, [b"\xff\x80", b"\x00\x00"], palette=[9, 99, 199]),
        "bit_depth_7_2x2.png": png(2, 2, 2, 7, [bytes(6)] * 2),
        "zero_by_zero.png": png(0, 0, 2, 8, []),
    }
    # Adam7 rows of a 5x5 grey+alpha image: passes 1..7, each a few filtered rows.
    passes = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)]
    raw = b""
    for x0, y0, dx, dy in passes:
        cols = len(range(x0, 5, dx))
        for y in range(y0, 5, dy):
            if cols:
                raw += b"\x00" + bytes(v for x in range(x0, 5, dx) for v in ((x * 50 + y * 3) & 255, 200))
    ihdr = struct.pack(">IIBBBBB", 5, 5, 8, 4, 0, 0, 1)
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    seeds["gray_alpha_interlaced_5x5.png"] = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) +
                                              chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    seeds["no_iend_2x2.png"] = png(2, 2, 2, 8, [bytes(6)] * 2)[:-12]
    whole = seeds["rgba_4x3.png"]
    seeds["truncated_rgba_4x3.png"] = whole[: len(whole) // 2]
    for name, data in seeds.items():
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
