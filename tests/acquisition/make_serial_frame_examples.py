#!/usr/bin/python3
"""Independent oracle for tests/acquisition/serial_frame_test.cpp and the worked example of
docs/acquisition-protocols.md: Geste serial frames laid out with struct and their CRC computed by
Python's binascii.crc_hqx (CRC-CCITT, polynomial 0x1021, not reflected; with initial value
0xFFFF that is CRC-16/CCITT-FALSE). Run: /usr/bin/python3 make_serial_frame_examples.py"""
import binascii
import struct


def frame(flags, bits, channels, scans, first_scan, rate_mhz, vref_uv, counts):
    width = 2 if bits <= 16 else 3
    body = bytes([0xA5, 0x5A, 1, flags, bits, channels, scans])
    body += struct.pack("<III", first_scan, rate_mhz, vref_uv)
    for c in counts:
        body += (c & ((1 << (8 * width)) - 1)).to_bytes(width, "little")
    return body + struct.pack("<H", binascii.crc_hqx(body[2:], 0xFFFF))


def show(name, data):
    print(name, len(data), "bytes:", " ".join("%02X" % b for b in data))


print("check value of '123456789': 0x%04X" % binascii.crc_hqx(b"123456789", 0xFFFF))
# 2 channels, 2 scans, 12-bit unipolar, first scan 1000, 100 Hz, Vref 3.3 V.
show("unipolar12", frame(0, 12, 2, 2, 1000, 100000, 3300000, [2048, 1024, 4095, 0]))
# 1 channel, 1 scan, 24-bit bipolar, first scan 7, 1 kHz, Vref 10 V, count -1234567.
show("bipolar24", frame(1, 24, 1, 1, 7, 1000000, 10000000, [-1234567]))
