"""Reading and writing results: one cell format, one atomic writer, one map reader, one table
reader.

Every CSV of the project (the CLI's maps, the pipeline's maps and tables) is written here, so
equal values give equal bytes everywhere: floats as "%.<digits>g" (10 digits for maps), -0.0 as
"0", NaN as "nan", infinities as "inf" / "-inf", booleans as "True" / "False", None as "".
Files are written to a temporary file in the target folder and moved into place, so a result is
either complete or absent; they get the permissions the umask gives, like any other tool's.
Every reader fails with one InputError line naming the file when it is missing or malformed:
an absent result is never read as an empty one.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
from collections.abc import Iterable, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from ..base.errors import InputError
from .float_cells import FAST_DIGITS, bytes_matrix, float_bytes

MAP_DIGITS = 10          # significant digits of a map cell
TABLE_DIGITS = 6         # of a study or region table cell
JSON_DIGITS = 8          # of a float in a results JSON file
CHUNK_ROWS = 20_000      # rows formatted at once (bounds the memory of a large table)
BOOL_FIELDS = ("valid", "converged")
TEXT_FIELDS = ("invalid_reason", "region")
_QUOTE_NEEDED = frozenset(',"\r\n')


# --------------------------------------------------------------------------- cells
def format_cell(value, digits: int = MAP_DIGITS) -> str:
    """Fixed, platform-independent text for one CSV cell (the rule of the module docstring)."""
    if isinstance(value, (bool, np.bool_)):
        return "True" if value else "False"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return f"%.{digits}g" % (float(value) + 0.0)   # + 0.0 turns -0.0 into 0.0
    if value is None:
        return ""
    return str(value)


def _column_cells(values, digits: int) -> tuple[str, list]:
    """(printf spec, Python values) of one column, so a whole row formats in one `%`."""
    arr = np.asarray(values)
    kind = arr.dtype.kind
    if kind == "b":
        return "%s", np.where(arr, "True", "False").tolist()
    if kind in "iu":
        return "%d", arr.tolist()
    if kind == "f":
        return f"%.{digits}g", (arr.astype(float) + 0.0).tolist()
    values = arr.tolist()
    if all(type(v) is str for v in values):        # text columns: nothing to format
        return "%s", [_quoted(v) for v in values]
    return "%s", [_quoted(format_cell(v, digits)) for v in values]


def _quoted(text: str) -> str:
    """The csv module's minimal quoting, for text cells."""
    if _QUOTE_NEEDED.isdisjoint(text):
        return text
    return '"' + text.replace('"', '""') + '"'


def format_columns(columns: Sequence, digits: int = MAP_DIGITS) -> str:
    """CSV lines (no header) of equal-length columns, formatted column by column.

    Each column's cells are built as bytes with numpy (floats: solver.io.float_cells) in a
    NUL-padded (n, width) matrix; the matrices side by side with the separators are one buffer,
    from which the NUL bytes are dropped. Text containing a NUL byte, and more than FAST_DIGITS
    digits, take the cell-by-cell rule instead, which gives the same text
    (tests/test_speed_format.py)."""
    return format_columns_utf8(columns, digits).decode("utf-8")


def format_columns_utf8(columns: Sequence, digits: int = MAP_DIGITS) -> bytes:
    """format_columns as UTF-8 bytes (what a binary handle writes without encoding again)."""
    arrays = [np.asarray(c) for c in columns]
    n = len(arrays[0]) if arrays else 0
    if n == 0 or not 1 <= digits <= FAST_DIGITS:
        return _format_columns_by_cell(arrays, digits).encode("utf-8")
    blocks = []
    for i, arr in enumerate(arrays):
        block = _column_bytes(arr, digits)
        if block is None:
            return _format_columns_by_cell(arrays, digits).encode("utf-8")
        blocks += [block, np.full((n, 1), ord("\n" if i == len(arrays) - 1 else ","), np.uint8)]
    return np.concatenate(blocks, axis=1).tobytes().translate(None, b"\x00")


def _format_columns_by_cell(arrays, digits):
    specs, cells = zip(*(_column_cells(c, digits) for c in arrays), strict=True)
    row = ",".join(specs) + "\n"
    return "".join([row % r for r in zip(*cells, strict=True)])


def _column_bytes(arr, digits):
    """The cells of one column as a NUL-padded uint8 matrix (n, width), or None when a cell
    holds a NUL byte (the buffer drops those)."""
    kind = arr.dtype.kind
    if kind == "b":
        return np.where(arr[:, None], _TRUE, _FALSE)
    if kind in "iu":
        return bytes_matrix(arr.astype("S21"))
    if kind == "f":
        return float_bytes(arr.astype(float), digits)
    values = arr.tolist()
    if all(type(v) is str for v in values):      # labels: each distinct one encoded once
        texts = dict.fromkeys(values)
        for v in texts:
            texts[v] = _quoted(v).encode()
        encoded = list(map(texts.__getitem__, values))
        distinct = texts.values()
    else:
        encoded = [_quoted(format_cell(v, digits)).encode() for v in values]
        distinct = encoded
    if any(b"\x00" in t for t in distinct):
        return None
    return bytes_matrix(np.array(encoded, dtype=bytes))


_TRUE = np.frombuffer(b"True\x00", np.uint8)
_FALSE = np.frombuffer(b"False", np.uint8)


def format_rows(rows: Iterable[Sequence], digits: int = TABLE_DIGITS) -> str:
    """CSV lines (no header) of row sequences, each cell by format_cell."""
    return "".join(",".join(_quoted(format_cell(v, digits)) for v in r) + "\n" for r in rows)


def header_line(names: Sequence[str]) -> str:
    return ",".join(_quoted(str(n)) for n in names) + "\n"


# --------------------------------------------------------------------------- atomic files
def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextmanager
def _atomic(path, mode: str, **open_args):
    """A handle whose content replaces `path` only when the block ends without error.

    The temporary file sits in the target folder (so os.replace is atomic) and gets the mode
    0666 minus the umask, as open() would give; on error it is removed and `path` is untouched.
    """
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    import tempfile  # here: it imports shutil, random, ... (ms of every start-up)

    handle, tmp = tempfile.mkstemp(dir=folder, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.fchmod(handle, 0o666 & ~_umask())
        with os.fdopen(handle, mode, **open_args) as out:
            yield out
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_text(path):
    """A UTF-8 text handle (newlines as written) that replaces `path` when the block ends."""
    return _atomic(path, "w", encoding="utf-8", newline="")


def atomic_binary(path):
    """A binary handle that replaces `path` when the block ends."""
    return _atomic(path, "wb")


def write_text(path, text: str) -> None:
    with atomic_text(path) as out:
        out.write(text)


def write_bytes(path, data: bytes) -> None:
    with _atomic(path, "wb") as out:
        out.write(data)


def write_png(path, fig, palette: bool = True) -> None:
    """A matplotlib figure as a deterministic PNG (no metadata, so the same figure gives the
    same bytes), into a folder made if needed; the figure is closed. With `palette`, quantised
    to 256 colours without dithering: the figures are flat colour fields and lines, so this is
    lossless to the eye and makes an embedded report about three times smaller."""
    import matplotlib.pyplot as plt

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if not palette:
        buf = io.BytesIO()
        fig.savefig(buf, format="png", metadata={"Software": None})
        plt.close(fig)
        write_bytes(path, buf.getvalue())
        return
    from PIL import Image

    image = _figure_rgb(fig)
    plt.close(fig)
    q = image.quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    out = io.BytesIO()
    q.save(out, format="PNG", optimize=True)
    write_bytes(path, out.getvalue())


def _figure_rgb(fig):
    """The figure's pixels as savefig draws them (at savefig.dpi, with the figure's own face
    colour: the style's savefig.facecolor is 'auto' and its bbox 'standard'), taken from the
    Agg canvas as a PIL image. This is the palette path's input: savefig would encode the same
    pixels as a PNG only for them to be decoded again at once (about 15 ms a figure)."""
    import matplotlib as mpl
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from PIL import Image

    canvas = fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
    dpi = mpl.rcParams["savefig.dpi"]
    fig.set_dpi(fig.dpi if dpi == "figure" else dpi)
    canvas.draw()
    size = canvas.get_width_height(physical=True)
    rgba = Image.frombuffer("RGBA", size, canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
    return rgba.convert("RGB")


def write_columns(path, columns: Mapping[str, Sequence], digits: int = MAP_DIGITS) -> None:
    """A CSV of named, equal-length columns (a solver table), in chunks of CHUNK_ROWS rows."""
    with atomic_text(path) as out:
        out.write(header_line(list(columns)))
        arrays = [np.asarray(c) for c in columns.values()]
        n = len(arrays[0]) if arrays else 0
        for start in range(0, n, CHUNK_ROWS):
            out.write(format_columns([a[start:start + CHUNK_ROWS] for a in arrays], digits))


def write_rows(path, header: Sequence[str], rows: Iterable[Sequence],
               digits: int = TABLE_DIGITS) -> None:
    """A CSV of rows (small tables), each cell by format_cell."""
    with atomic_text(path) as out:
        out.write(header_line(header))
        out.write(format_rows(rows, digits))


def json_ready(obj, digits: int = JSON_DIGITS):
    """Floats rounded to `digits` significant digits, NaN / inf as null, numpy as Python."""
    if isinstance(obj, dict):
        return {k: json_ready(v, digits) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [json_ready(v, digits) for v in obj]
    if isinstance(obj, (np.bool_, bool)):
        return bool(obj)
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        v = float(obj)
        return float(f"{v:.{digits}g}") if math.isfinite(v) else None
    return obj


def write_json(path, data, indent: int | None = None) -> None:
    """Stable JSON (json_ready values, no NaN); compact unless `indent` is given."""
    separators = (",", ": ") if indent is not None else (",", ":")
    text = json.dumps(json_ready(data), indent=indent, separators=separators, allow_nan=False)
    write_text(path, text + "\n")


def decode_utf8(data: bytes, source, expected: str) -> str:
    """Bytes of a file as text (UTF-8, a leading byte-order mark dropped); a byte that is not
    UTF-8 is one InputError line naming the source, the line and the byte."""
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[:exc.start].count(b"\n") + 1
        raise InputError(f"{source}: line {line}: byte 0x{data[exc.start]:02x} is not UTF-8: "
                         f"expected {expected}") from None


def _read_text(path, expected: str) -> str:
    """A UTF-8 file's text; a missing, unreadable or non-UTF-8 file is one InputError line."""
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror}): expected {expected}") from None
    return decode_utf8(data, path, expected)


def read_json(path):
    """A results JSON file; missing or malformed is an error naming the file."""
    text = _read_text(path, "a JSON file")
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}: line {exc.lineno}: not valid JSON ({exc.msg})") from None


# --------------------------------------------------------------------------- tables
def _csv_rows(path, expected: str) -> tuple[list[str], list[list[str]]]:
    """(header, rows) of a CSV file whose rows all have the header's length."""
    text = _read_text(path, expected)
    try:
        header, *rows = csv.reader(io.StringIO(text, newline=""))
    except ValueError:       # no line at all
        raise InputError(f"{path}: empty file: expected {expected} with a header line") from None
    except csv.Error as exc:
        raise InputError(f"{path}: not valid CSV ({exc}): expected {expected}") from None
    if not header:
        raise InputError(f"{path}: line 1 is empty: expected {expected} with a header line")
    for i, row in enumerate(rows):
        if len(row) != len(header):
            raise InputError(f"{path}: line {i + 2}: {len(row)} cells: expected "
                             f"{len(header)}, one per column of the header")
    return header, rows


def read_table(path, required: Sequence[str] = ()) -> list[dict[str, str]]:
    """The rows of a results table (a CSV written by write_rows) as {column: cell text};
    `required` columns must be in the header. Cells stay text: the reader converts (a blank or
    'nan' cell is no number)."""
    header, rows = _csv_rows(path, "a CSV table")
    missing = [k for k in required if k not in header]
    if missing:
        raise InputError(f"{path}: line 1: column '{missing[0]}' is missing: expected the "
                         f"columns {', '.join(required)}")
    return [dict(zip(header, row, strict=True)) for row in rows]


# --------------------------------------------------------------------------- maps
class Map:
    """One map (docs/CONTRACT.md) as 2-D arrays over its (roll, radius) grid.

    `roll_deg` and `radius_m` are the sorted grid axes; `m[field]` is a (roll, radius) array:
    float for numbers, bool for `valid` / `converged`, str objects for the text fields.
    """

    def __init__(self, columns: Mapping[str, Sequence]):
        roll = np.asarray(columns["roll_deg"], float)
        radius = np.asarray(columns["radius_m"], float)
        self.roll_deg, self.radius_m = np.unique(roll), np.unique(radius)
        shape = (self.roll_deg.size, self.radius_m.size)
        if roll.size != shape[0] * shape[1]:
            raise ValueError(f"map of {roll.size} states is not a full grid of {shape[0]} rolls "
                             f"x {shape[1]} radii")
        order = np.lexsort((radius, roll))
        self.fields = {}
        for key, values in columns.items():
            arr = np.asarray(values)[order]
            if key in BOOL_FIELDS:
                arr = arr.astype(bool)
            elif arr.dtype.kind in "fiu":
                arr = arr.astype(float)
            self.fields[key] = arr.reshape(shape)
        self.valid = self.fields["valid"]

    def __getitem__(self, key):
        return self.fields[key]

    def __contains__(self, key):
        return key in self.fields


def _parse_column(path, name, raw, line0, blank_is_nan=False, bools=BOOL_FIELDS,
                  texts=TEXT_FIELDS):
    if blank_is_nan and name not in bools and name not in texts:
        raw = ["nan" if text == "" else text for text in raw]
    if name in bools:
        values = np.asarray(raw, dtype=object)
        ok = (values == "True") | (values == "False")
        if not ok.all():
            row = int(np.argmin(ok))
            raise InputError(f"{path}: line {line0 + row}, column '{name}' = {raw[row]!r}: "
                             "expected True or False")
        return values == "True"
    if name in texts:
        return np.asarray(raw, dtype=object)
    try:
        return np.asarray(raw, dtype=float)
    except ValueError:
        for row, text in enumerate(raw):
            try:
                float(text)
            except ValueError:
                raise InputError(f"{path}: line {line0 + row}, column '{name}' = {text!r}: "
                                 "expected a number") from None
        raise


def read_map(path, required: Sequence[str] = ("roll_deg", "radius_m", "valid")) -> Map:
    """Read a map CSV written by write_columns; a missing or malformed file is an error."""
    header, rows = _csv_rows(path, "a map CSV")
    missing = [k for k in required if k not in header]
    if missing:
        raise InputError(f"{path}: line 1: column '{missing[0]}' is missing: expected the "
                         "map columns of docs/CONTRACT.md")
    cells = list(zip(*rows, strict=True)) if rows else [()] * len(header)
    columns = {name: _parse_column(path, name, list(raw), 2)
               for name, raw in zip(header, cells, strict=True)}
    try:
        return Map(columns)
    except ValueError as exc:
        raise InputError(f"{path}: {exc}: expected one state per (roll, radius)") from None


def read_columns(path, required: Sequence[str] = (), bool_columns: Sequence[str] = (),
                 text_columns: Sequence[str] = ()) -> dict[str, np.ndarray]:
    """A numeric table (a solver table that is not a full grid, e.g. states along a test or a
    sweep) as {column: array}, typed as in a map: bool for `valid` / `converged` and
    `bool_columns`, str objects for the text fields and `text_columns`, float for the others,
    where a blank cell is NaN (no value)."""
    header, rows = _csv_rows(path, "a CSV table")
    missing = [k for k in required if k not in header]
    if missing:
        raise InputError(f"{path}: line 1: column '{missing[0]}' is missing: expected the "
                         f"columns {', '.join(required)}")
    cells = list(zip(*rows, strict=True)) if rows else [()] * len(header)
    bools, texts = (*BOOL_FIELDS, *bool_columns), (*TEXT_FIELDS, *text_columns)
    return {name: _parse_column(path, name, list(raw), 2, blank_is_nan=True, bools=bools,
                                texts=texts)
            for name, raw in zip(header, cells, strict=True)}
