#!/usr/bin/env python3
"""Writes the small NI-text and CSV test files of tests/data/ni-text and tests/data/csv.

The files are hand-designed (see the READMEs for what each one exercises); this script only
makes their exact bytes reproducible: Windows-1252 headers, CRLF endings, a missing final
newline. Channel values are a simple closed form so a test can name any cell:
    value(channel k, row i) = BASE[k] + 0.0001234 * (k + 1) * i + 0.0003 * sin(0.7 * (k + 1) * i),
printed with 7 decimals (the sine keeps a channel from looking like a constant-step time column).
Run from anywhere: python3 tests/data/ni-text/make_files.py
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
CSV = os.path.join(HERE, "..", "csv")
BASE = [2.4512031, 2.5103320, 3.1405519, 2.7430012, 1.6521987, 2.2629934, 5.0012001]
NAMES = ["Ax", "Ay", "Az", "Hx", "Hy", "Hz", "Vcc"]


def value(k, i):
    return BASE[k] + 0.0001234 * (k + 1) * i + 0.0003 * math.sin(0.7 * (k + 1) * i)


def fmt(v, decimals, comma=False):
    s = f"{v:.{decimals}f}"
    return s.replace(".", ",") if comma else s


def write(path, text, encoding="utf-8", newline="\n", final_newline=True):
    data = text.replace("\n", newline)
    if not final_newline and data.endswith(newline):
        data = data[: -len(newline)]
    with open(path, "wb") as f:
        f.write(data.encode(encoding))


def rows(n, rate, comma=False, sep="\t", time=True, channels=7, time_decimals=6):
    out = []
    for i in range(n):
        cells = [fmt(i / rate, time_decimals, comma)] if time else []
        cells += [fmt(value(k, i), 7, comma) for k in range(channels)]
        out.append(sep.join(cells))
    return "\n".join(out) + "\n"


def ni(path_name, **kw):
    return os.path.join(HERE, path_name)


english_header = ("Task Name\tGeste simulator\nDate\t2026-12-13\nStart Time\t10:31:12.345\n"
                  "Sample Rate (Hz)\t200\nChannels\t7\n\n")
names = "\t".join(["Time (s)"] + [f"{n} (V)" for n in NAMES]) + "\n"
write(ni("english_200hz.txt"), english_header + names + rows(12, 200.0))

french_header = ("Nom de la tâche\tSimulateur Geste\nDate\t13/12/2026\nHeure de début\t10:31:12,345\n"
                 "Fréquence d'échantillonnage (Hz)\t200\nVoies\t7\n\n")
french_names = "\t".join(["Temps (s)"] + [f"{n} (V)" for n in NAMES]) + "\n"
write(ni("french_200hz.txt"), french_header + french_names + rows(12, 200.0, comma=True),
      encoding="cp1252", newline="\r\n")

# No time column: the header's rate is the time base.
no_time_names = "\t".join(f"{n} (V)" for n in NAMES) + "\n"
write(ni("no_time_column.txt"), english_header + no_time_names + rows(10, 200.0, time=False))

# NI-DAQmx / NI MAX log names: Dev1/ai0..Dev1/ai6, read in the medallion order with a warning.
daq_names = "\t".join(["Time"] + [f"Dev1/ai{k}" for k in range(7)]) + "\n"
write(ni("daqmx_dev1_ai.txt"), "Sample Rate\t1000\n\n" + daq_names + rows(8, 1000.0))

# ISO 8601 date-times as the first column, 100 Hz (10 ms steps), no header rate.
lines = []
for i in range(10):
    ms = 345 + 10 * i
    lines.append(f"2026-12-13 10:31:{12 + ms // 1000:02d}.{ms % 1000:03d}\t" +
                 "\t".join(fmt(value(k, i), 7) for k in range(6)))
write(ni("datetime_iso.txt"),
      "Date/Time\tAx (V)\tAy (V)\tAz (V)\tHx (V)\tHy (V)\tHz (V)\n" + "\n".join(lines) + "\n")

# French spreadsheet: d/m/y h:m:s,fff, ';' delimiter, decimal comma, CRLF, Windows-1252.
lines = []
for i in range(10):
    ms = 990 + 5 * i   # crosses a second boundary: 12,990 .. 13,035
    lines.append(f"13/12/2026 10:31:{12 + ms // 1000:02d},{ms % 1000:03d};" +
                 ";".join(fmt(value(k, i), 7, comma=True) for k in range(6)))
write(ni("datetime_french_excel.txt"),
      "Horodatage;acc_x;acc_y;acc_z;mag_x;mag_y;mag_z\n" + "\n".join(lines) + "\n",
      encoding="cp1252", newline="\r\n")

# LabVIEW graph export: one (time, value) column pair per channel.
pair_names = "\t".join(f"Time - {n}\t{n}" for n in NAMES[:6]) + "\n"
lines = []
for i in range(9):
    t = fmt(i / 200.0, 6)
    lines.append("\t".join(f"{t}\t{fmt(value(k, i), 7)}" for k in range(6)))
write(ni("graph_export_pairs.txt"), pair_names + "\n".join(lines) + "\n")

# Spreadsheet "text (space-aligned)": names with spaces inside, runs of spaces between.
lines = ["Time (s)    Ax (V)     Ay (V)     Az (V)     Hx (V)     Hy (V)     Hz (V)"]
for i in range(8):
    lines.append("  ".join([f"{i / 200.0:8.4f}"] + [f"{value(k, i):9.7f}" for k in range(6)]))
write(ni("spaces_aligned.txt"), "\n".join(lines) + "\n")

# Nothing but numbers: 7 columns, no names, no time: needs --rate, medallion order.
write(ni("headerless_7ch.txt"), rows(6, 100.0, time=False))

# --- files that must be refused (each with its exact position in the tests) ---
write(ni("bad_text_cell.txt"), english_header + names +
      rows(3, 200.0).replace(fmt(value(1, 1), 7), fmt(value(1, 1), 7).replace("1", "O", 1), 1))  # row 2, Ay
write(ni("bad_ragged_row.txt"), english_header + names +
      "\n".join(r for r in rows(4, 200.0).splitlines()[:2]) + "\n" +
      "\t".join(rows(4, 200.0).splitlines()[2].split("\t")[:6]) + "\n" +
      rows(4, 200.0).splitlines()[3] + "\n")
write(ni("bad_nan.txt"), english_header + names +
      rows(3, 200.0).replace(fmt(value(3, 1), 7), "NaN", 1))          # row 2, Hx
write(ni("bad_overflow.txt"), english_header + names +
      rows(3, 200.0).replace(fmt(value(4, 1), 7), "1e999", 1))      # row 2, Hy
write(ni("bad_truncated_last_line.txt"), english_header + names + rows(4, 200.0)[:-30],
      final_newline=False)
write(ni("bad_truncated_mid_number.txt"), english_header + names + rows(4, 200.0)[:-6],
      final_newline=False)                                           # ends "...\t5.003"
write(ni("bad_no_numbers.txt"), "This is a README, not a session.\nIt has two lines of text.\n")
with open(ni("bad_binary.txt"), "wb") as f:
    f.write(b"Time\tAx\n0.0\t2.5\n\x00\x01\x02PK\x03\x04binary\n")

# --- CSV ---
def csv_rows(n, rate, time=True, sep=","):
    return rows(n, rate, sep=sep, time=time, channels=6)

csv_names = "time_s,ax,ay,az,hx,hy,hz\n"
write(os.path.join(CSV, "plain.csv"), csv_names + csv_rows(10, 50.0))
write(os.path.join(CSV, "with_metadata.csv"),
      "# software: geste 0.1.0\n# calibration: calib-2026-12-13.json\n# filter: lowpass 2 Hz, order 5\n"
      + csv_names + csv_rows(10, 50.0))
write(os.path.join(CSV, "excel_utf8_bom_crlf.csv"),
      "\ufeffTime (s),Ax (V),Ay (V),Az (V),Hx (V),Hy (V),Hz (V),Vcc (V)\n" + rows(6, 100.0, sep=","),
      newline="\r\n")
write(os.path.join(CSV, "quoted_header.csv"),
      '"Time (s)","Acc X, raw (V)","Acc ""Y"" (V)","Acc Z (V)"\n' +
      "\n".join(",".join(r.split(",")[:4]) for r in rows(5, 10.0, sep=",").splitlines()) + "\n")
write(os.path.join(CSV, "no_header_time_first.csv"), rows(8, 250.0, sep=",", channels=6))
write(os.path.join(CSV, "irregular_time.csv"),
      "time_s,ax,ay\n0.000,2.45,2.51\n0.010,2.46,2.52\n0.023,2.47,2.53\n0.029,2.48,2.54\n"
      "0.041,2.49,2.55\n")
write(os.path.join(CSV, "excel_fr_semicolon.csv"),
      "Temps (s);Ax (V);Ay (V);Az (V);Hx (V);Hy (V);Hz (V)\n" +
      rows(5, 200.0, comma=True, sep=";", channels=6), newline="\r\n")
write(os.path.join(CSV, "trailing_comma.csv"),
      "time_s,ax,ay,\n" + "\n".join(r + "," for r in
                                    rows(4, 10.0, sep=",", channels=2).splitlines()) + "\n")
