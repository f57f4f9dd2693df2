"""Writes the layout DBC files of this folder (run it after changing it; the files are committed).

    python tests/data/can/generate.py

* ``classic_layouts.dbc``: 8-byte messages, every length 1..64 in both byte orders, signed and
  unsigned, at unaligned start bits, with a spread of factors and offsets (integer factors on
  64-bit signals, where exact integer arithmetic matters), ``[0|0]`` ranges;
* ``fd_layouts.dbc``: CAN FD messages (12..64 bytes) whose signals lie past byte 8, including
  57..64-bit signals spanning nine bytes and signals ending in the last byte, one extended ID;
* ``mux_ranges_floats.dbc`` is written by hand (multiplexing, ranges, IEEE floats).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
HEADER = '''VERSION ""

NS_ :

BS_:

BU_: ECU

'''
FD_ATTRIBUTES = (
    'BA_DEF_ BO_ "VFrameFormat" ENUM "StandardCAN","ExtendedCAN",' + '"reserved",' * 12
    + '"StandardCAN_FD","ExtendedCAN_FD";\nBA_DEF_DEF_ "VFrameFormat" "StandardCAN";\n'
)
#: (factor, offset) cycled over the signals: identity, decimal, negative, integer, tiny, offset-only
CONVERSIONS = [("1", "0"), ("0.1", "0"), ("0.01", "-40"), ("-0.5", "100"), ("3", "-7"), ("2", "0"),
               ("1E-06", "0"), ("0.25", "0.125"), ("1", "-1000"), ("-1", "0"), ("7.5", "-3.25"),
               ("0.0001220703125", "0")]


def sawtooth(network_bit: int) -> int:
    """DBC Motorola start bit (the MSB, sawtooth numbering) of a signal starting at ``network_bit``."""
    return (network_bit // 8) * 8 + 7 - network_bit % 8


def signal_line(name: str, first: int, length: int, motorola: bool, signed: bool, conversion: tuple[str, str],
                span: str = "[0|0]") -> str:
    start = sawtooth(first) if motorola else first
    order = "0" if motorola else "1"
    sign = "-" if signed else "+"
    factor, offset = conversion
    return f' SG_ {name} : {start}|{length}@{order}{sign} ({factor},{offset}) {span} "" ECU\n'


def classic(rng: np.random.Generator) -> str:
    out = [HEADER]
    frame = 0x100
    k = 0
    for motorola in (False, True):
        for signed in (False, True):
            for length in range(1, 65):
                first = int(rng.integers(0, 64 - length + 1))  # Intel: LSB; Motorola: network MSB
                if first % 8 == 0 and length < 64:
                    first += 1 if first + length < 64 else -1  # prefer unaligned starts
                tag = f"{'M' if motorola else 'I'}{'S' if signed else 'U'}{length}"
                lines = [f"BO_ {frame} {tag}: 8 ECU\n"]
                lines.append(signal_line(f"{tag}_A", first, length, motorola, signed, CONVERSIONS[k % 12]))
                k += 1
                rest = 64 - (first + length)
                if rest > 0:  # a second signal in the bits after it, in the same order
                    size = int(rng.integers(1, rest + 1))
                    lines.append(signal_line(f"{tag}_B", first + length, size, motorola, not signed,
                                             CONVERSIONS[k % 12]))
                    k += 1
                out += [*lines, "\n"]
                frame += 1
    return "".join(out)


def fd(rng: np.random.Generator) -> str:
    out = [HEADER]
    frame = 0x400
    attributes = []
    k = 0
    for size in (12, 16, 20, 24, 32, 48, 64, 64, 64, 64, 64, 64):
        for motorola in (False, True):
            lines = [f"BO_ {frame} FD_{frame:X}: {size} ECU\n"]
            bit = int(rng.integers(56, 72))  # the first signal starts around byte 8
            n = 0
            while bit < size * 8:
                length = int(rng.choice([int(rng.integers(1, 65)), int(rng.integers(57, 65))]))
                if bit + length > size * 8:
                    length = size * 8 - bit  # the last signal ends in the last byte
                signed = bool(rng.integers(0, 2))
                conversion = CONVERSIONS[k % 12]
                lines.append(signal_line(f"S{n}_{length}", bit, length, motorola, signed, conversion))
                k += 1
                n += 1
                bit += length + int(rng.integers(0, 4))
            out += [*lines, "\n"]
            attributes.append(f'BA_ "VFrameFormat" BO_ {frame} 14;\n')
            frame += 1
    # one extended-ID CAN FD message (bit 31 = extended), 64-bit signals spanning nine bytes
    ext = 0x80000000 | 0x18DAF110
    out.append(f"BO_ {ext} FD_EXT: 64 ECU\n")
    out.append(signal_line("NINE_I", 8 * 9 + 3, 64, False, True, ("1", "0")))
    out.append(signal_line("NINE_M", 8 * 20 + 5, 64, True, False, ("3", "1")))
    out.append(signal_line("LAST_BYTES", 8 * 60 + 1, 31, False, False, ("0.5", "0")))
    out.append("\n")
    attributes.append(f'BA_ "VFrameFormat" BO_ {ext} 15;\n')
    return "".join(out) + FD_ATTRIBUTES + "".join(attributes)


def main() -> None:
    rng = np.random.default_rng(20261212)
    (HERE / "classic_layouts.dbc").write_text(classic(rng))
    (HERE / "fd_layouts.dbc").write_text(fd(rng))


if __name__ == "__main__":
    main()
