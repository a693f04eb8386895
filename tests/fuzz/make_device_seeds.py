#!/usr/bin/python3
"""Seed inputs for fuzz_labjack_stream and fuzz_serial_frame (tests/data/labjack-stream,
tests/data/serial-frames), written from the protocols' definitions with an independent
implementation (struct, binascii), not by Geste. Run from the repository's root:
/usr/bin/python3 tests/fuzz/make_device_seeds.py"""
import binascii
import struct


def cs8(data):
    # The User's Guide's Checksum8: the sum's two bytes added, twice.
    s = sum(data)
    s = (s & 0xFF) + (s >> 8)
    s = (s & 0xFF) + (s >> 8)
    return s & 0xFF


def stream_packet(counter, samples, errorcode=0, timestamp=0, backlog=0):
    body = bytearray([0, 0xF9, 4 + len(samples), 0xC0, 0, 0])
    body += struct.pack("<IBB", timestamp, counter, errorcode)
    body += struct.pack("<%dH" % len(samples), *samples)
    body += bytes([backlog, 0])
    c16 = sum(body[6:]) & 0xFFFF
    body[4:6] = struct.pack("<H", c16)
    body[0] = cs8(body[1:6])
    return bytes(body)


def labjack_seed(name, channels, spp, mode, packets):
    # Input layout of fuzz_labjack_stream: channels-1, samples per packet-1, mode, then bytes.
    data = bytes([channels - 1, spp - 1, mode]) + b"".join(packets)
    open("tests/data/labjack-stream/" + name, "wb").write(data)


samples = [(33523 + 97 * k) % 65536 for k in range(25 * 8)]
normal = [stream_packet(p, samples[25 * p:25 * p + 25]) for p in range(8)]
labjack_seed("seven-channels.bin", 7, 25, 0, normal)
labjack_seed("lost-packet.bin", 7, 25, 0, normal[:3] + normal[4:])
recovery = [stream_packet(0, samples[:25]), stream_packet(1, samples[25:50], 59),
            stream_packet(2, samples[50:55] + [0xFFFF] * 5 + samples[55:70], 60, 9),
            stream_packet(3, samples[70:95])]
labjack_seed("auto-recovery.bin", 5, 25, 0, recovery)
labjack_seed("sealed-mode.bin", 3, 25, 1, normal[:4])


def serial_frame(flags, bits, channels, scans, first, rate_mhz, vref_uv, counts):
    width = 2 if bits <= 16 else 3
    body = bytes([0xA5, 0x5A, 1, flags, bits, channels, scans])
    body += struct.pack("<III", first, rate_mhz, vref_uv)
    for c in counts:
        body += (c & ((1 << (8 * width)) - 1)).to_bytes(width, "little")
    return body + struct.pack("<H", binascii.crc_hqx(body[2:], 0xFFFF))


frames = b"".join(serial_frame(0, 12, 7, 4, 100 + 4 * k, 10000000, 3300000,
                               [(k * 31 + i * 7) % 4096 for i in range(28)]) for k in range(6))
open("tests/data/serial-frames/seven-channels.bin", "wb").write(frames)
bipolar = b"".join(serial_frame(1, 24, 2, 3, 7 + 3 * k, 1000000, 10000000,
                                [(-1234567 + 99991 * (k * 6 + i)) for i in range(6)]) for k in (0, 1, 3, 2))
open("tests/data/serial-frames/bipolar24-reordered.bin", "wb").write(b"\x13\x37" + bipolar)
