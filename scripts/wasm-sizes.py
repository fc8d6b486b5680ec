#!/usr/bin/env python3
"""What a wasm module's code is made of: function body bytes summed by crate.

Usage: scripts/wasm-sizes.py MODULE.wasm [N]   (a module with its name section, as cargo builds
it before wasm-opt: target/wasm32-unknown-unknown/web/*.wasm). Prints the N largest crates.

Written here rather than installing twiggy: that is one more crates.io build on 2 cores for a
table this small script gives.
"""
import re
import sys
from collections import Counter


def leb(data, at):
    value = shift = 0
    while True:
        byte = data[at]
        at += 1
        value |= (byte & 0x7F) << shift
        shift += 7
        if byte < 0x80:
            return value, at


def sections(data):
    at = 8
    while at < len(data):
        kind = data[at]
        size, at = leb(data, at + 1)
        yield kind, data[at:at + size]
        at += size


def crate_of(name):
    if name.startswith("_ZN"):
        match = re.match(r"_ZN(\d+)", name)
        if match:
            n = int(match.group(1))
            return name[3 + len(match.group(1)):3 + len(match.group(1)) + n]
    # Legacy symbol escapes: `_$LT$tract_core..ops..X$u20$as$u20$…` is `<tract_core::ops::X as …`.
    while name.startswith(("_$LT$", "$LT$", "_$RF$", "$RF$")):
        name = name.split("$", 2)[2]
    name = name.replace("..", "::")
    name = name.lstrip("<&*").replace("impl ", "")
    name = re.sub(r"^dyn ", "", name)
    head = re.split(r"::|<| as |\[|\(", name, maxsplit=1)[0]
    return head or "?"


def main():
    data = open(sys.argv[1], "rb").read()
    top = int(sys.argv[2]) if len(sys.argv) > 2 else 25
    imported = 0
    bodies = []
    names = {}
    for kind, body in sections(data):
        if kind == 2:  # imports: functions come first in the index space
            count, at = leb(body, 0)
            for _ in range(count):
                for _ in range(2):
                    length, at = leb(body, at)
                    at += length
                desc = body[at]
                at += 1
                if desc == 0:
                    imported += 1
                    _, at = leb(body, at)
                elif desc == 1:
                    at += 1
                    flags, at = leb(body, at)
                    _, at = leb(body, at)
                    if flags & 1:
                        _, at = leb(body, at)
                elif desc == 2:
                    flags, at = leb(body, at)
                    _, at = leb(body, at)
                    if flags & 1:
                        _, at = leb(body, at)
                elif desc == 3:
                    at += 2
                else:
                    _, at = leb(body, at)
        elif kind == 10:
            count, at = leb(body, 0)
            for _ in range(count):
                size, at = leb(body, at)
                bodies.append(size)
                at += size
        elif kind == 0:
            length, at = leb(body, 0)
            if body[at:at + length] != b"name":
                continue
            at += length
            while at < len(body):
                sub = body[at]
                size, at = leb(body, at + 1)
                end = at + size
                if sub == 1:
                    count, at = leb(body, at)
                    for _ in range(count):
                        idx, at = leb(body, at)
                        length, at = leb(body, at)
                        names[idx] = body[at:at + length].decode("utf-8", "replace")
                        at += length
                at = end
    by_crate = Counter()
    for idx, size in enumerate(bodies):
        by_crate[crate_of(names.get(idx + imported, "?"))] += size
    total = sum(bodies)
    print(f"{len(data):>10} bytes in the module, {total} in {len(bodies)} function bodies")
    for crate, size in by_crate.most_common(top):
        print(f"{size:>10}  {100 * size / total:5.1f} %  {crate}")


main()
