"""Loading a DBC file with cantools: strictly first, then leniently, saying what was repaired where.

Real DBC files often break cantools' strict rules (overlapping signals, a signal past the message's
declared length) or its grammar (a ``CM_ SG_`` comment without a signal name, a factor written
``.25``, a name starting with a digit, a statement missing its ``;``). :func:`load_dbc` first loads
the file strictly; if that fails it loads it with ``strict=False`` and, while the parser still
refuses it, repairs the statement the parser or loader names and tries again:

========================================================  ===========================================
problem                                                   repair
========================================================  ===========================================
overlapping signals, a signal past the message length     loaded without the strict checks
a number without its leading digit (``.25``)              read as ``0.25``
a statement that lacks its closing ``;``                  the ``;`` is added
a 12..29-bit frame ID not marked extended (bit 31)        read as a 29-bit extended ID
a frame ID over 29 bits                                   the message is ignored
``VAL_`` / ``SIG_VALTYPE_`` for a signal not defined      the statement is ignored
a ``BO_``/``SG_`` line with a string left open            that line is ignored
a ``BO_``/``SG_`` line cut short                          that line is ignored
any other statement the parser refuses                    that statement is ignored (a ``BO_``: the
                                                          message with its signals)
a message name defined twice (cantools' warning)          the last one is used (said, not refused)
========================================================  ===========================================

Every repair is a :class:`DbcProblem` naming the line (line numbers are those of the file: a
repaired statement keeps its lines); :meth:`LoadedDbc.warnings` puts them in one line per kind. A
file that still fails, or one the parser refuses where no statement can be repaired, is a
:class:`~replay.errors.DbcError` naming the file, the line and the cause.

This module is the one place that talks to cantools' loader and its exception types.
"""

from __future__ import annotations

import contextlib
import dataclasses
import logging
import re
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from replay.errors import DbcError

logger = logging.getLogger(__name__)

#: The most repairs tried on one file before giving up (each one re-parses the file).
MAX_REPAIRS = 50
#: How many places of one kind of problem a warning line lists.
LISTED = 3

#: DBC keywords that start a statement (the ``NS_`` section lists them alone on a line; those
#: lines start no statement).
_KEYWORDS = [
    "VERSION", "NS_", "BS_", "BU_", "BO_", "SG_", "CM_", "BA_DEF_", "BA_DEF_DEF_", "BA_", "VAL_",
    "VAL_TABLE_", "SIG_VALTYPE_", "SG_MUL_VAL_", "BO_TX_BU_", "SIG_GROUP_", "EV_", "ENVVAR_DATA_",
    "BA_DEF_REL_", "BA_DEF_DEF_REL_", "BA_REL_", "BA_SGTYPE_", "SGTYPE_", "SGTYPE_VAL_", "SIG_TYPE_REF_",
    "CAT_DEF_", "CAT_", "FILTER", "BU_SG_REL_", "BU_EV_REL_", "BU_BO_REL_",
]
_STATEMENT = re.compile(
    r"^[ \t]*(?P<kw>" + "|".join(sorted(_KEYWORDS, key=len, reverse=True)) + r")(?=[ \t]*:|[ \t]+\S)"
)
#: Statements that end with ``;`` (the others end at the end of their line).
_SEMICOLON = frozenset(_KEYWORDS) - {"VERSION", "NS_", "BS_", "BU_", "BO_", "SG_"}
_MESSAGE = re.compile(r"^[ \t]*BO_[ \t]+(?P<id>\d+)[ \t]+(?P<name>[^\s:]+)")
_SIGNAL = re.compile(r"^[ \t]*SG_[ \t]+(?P<name>[^\s:]+)")
#: Complete one-line statements (what the parser needs of them), to tell an incomplete one.
_COMPLETE = {
    "SG_": re.compile(r'^[ \t]*SG_[ \t]+\S+([ \t]+\S+)?[ \t]*:[ \t]*\d+\|\d+@[01][+-][ \t]*\([^)]*\)[ \t]*'
                      r'\[[^\]]*\][ \t]*"[^"]*"[ \t]*\S'),
    "BO_": re.compile(r"^[ \t]*BO_[ \t]+\d+[ \t]+\S+[ \t]*:[ \t]*\d+[ \t]+\S"),
}
#: A number without its leading digit in a signal line's numeric fields: ``(.25,-.5) [-.1|.1]``.
_BARE_FRACTION = re.compile(r"(?<=[(,\[|])([ \t]*[-+]?)\.(?=\d)")
#: Frame IDs in statements that refer to a message.
_ID_REFERENCE = re.compile(
    r"\b(?P<kw>BO_|SG_|VAL_|SIG_VALTYPE_|SG_MUL_VAL_|BO_TX_BU_|SIG_GROUP_|SIG_TYPE_REF_|BU_BO_REL_[ \t]+\S+)"
    r"(?P<gap>[ \t]+)(?P<id>\d+)\b"
)
_EXTENDED = 0x80000000


@dataclass(frozen=True, slots=True)
class DbcProblem:
    """One thing lenient loading met and what it did about it."""

    kind: str  # groups the problems of one warning line
    line: int | None  # 1-based line in the file
    reason: str
    action: str


@dataclass(frozen=True)
class LoadedDbc:
    """A loaded database, how (strictly or not) and the problems met on the way."""

    path: Path
    database: Any  # cantools.database.can.Database
    lenient: bool
    problems: tuple[DbcProblem, ...] = ()
    #: message name -> the line where it was ignored; (message, signal) -> line likewise
    dropped_messages: dict[str, int] = field(default_factory=dict)
    dropped_signals: dict[tuple[str, str], int] = field(default_factory=dict)

    def warnings(self) -> list[str]:
        """One line per kind of problem, in the order of the file: the first one in full, the count
        and lines of the others."""
        kinds: dict[str, list[DbcProblem]] = {}
        for problem in sorted(self.problems, key=lambda p: p.line or 0):
            kinds.setdefault(problem.kind, []).append(problem)
        lines = []
        for group in sorted(kinds.values(), key=lambda g: g[0].line or 0):
            first = group[0]
            where = f"{self.path}:{first.line}" if first.line else str(self.path)
            text = f"{where}: {first.reason}: {first.action}"
            if len(group) > 1:
                others = [str(p.line) for p in group[1:] if p.line]
                listed = ", ".join(others[:LISTED]) + (", ..." if len(others) > LISTED else "")
                text += f" (and {len(group) - 1} more like it" + (f", lines {listed})" if listed else ")")
            lines.append(text)
        return lines


def load_dbc(path: str | Path) -> LoadedDbc:
    """Load a DBC (or KCD, SYM, ARXML) file: strictly, else leniently with repairs (module docstring)."""
    import cantools

    path = Path(path)
    fmt = path.suffix.lower().lstrip(".")
    fmt = fmt if fmt in ("arxml", "kcd", "sym") else "dbc"
    text = _read(path, "cp1252" if fmt in ("dbc", "sym") else "utf-8")
    if not text.strip():
        raise DbcError(f"{path}: empty file, not a DBC file")

    logged: list[logging.LogRecord] = []

    def load(source: str, strict: bool) -> Any:
        logged.clear()
        try:
            with _captured_cantools_log(logged):
                return cantools.database.load_string(source, database_format=fmt, strict=strict)
        except cantools.database.UnsupportedDatabaseFormatError as err:
            cause = err.e_dbc or err.e_kcd or err.e_sym or err.e_arxml or err
            raise _Refused(cause) from err

    try:
        loaded = LoadedDbc(path, load(text, strict=True), lenient=False)
    except _Refused as refused:
        strict_cause = refused.cause
        if fmt != "dbc":
            try:
                database = load(text, strict=False)
            except _Refused as refused:
                cause = refused.cause
                raise DbcError(f"{path}: unreadable {fmt.upper()} file: {_one_line(cause)}") from cause
            problems = (DbcProblem("strict", None, f"strict checks failed ({_one_line(strict_cause)})",
                                   "loaded without them"),)
            loaded = LoadedDbc(path, database, lenient=True, problems=problems)
        else:
            loaded = _load_lenient(path, text, lambda source: load(source, strict=False))
    duplicates = _duplicates(logged, _Text(text))
    if duplicates:
        loaded = dataclasses.replace(loaded, problems=loaded.problems + duplicates)
    return _checked(loaded)


@contextlib.contextmanager
def _captured_cantools_log(records: list[logging.LogRecord]) -> Iterator[None]:
    """cantools' own warnings while loading (duplicate messages), kept instead of printed: they
    become problems with a line, said once."""
    log = logging.getLogger("cantools")
    handler = _ListHandler(records)
    propagate = log.propagate
    log.addHandler(handler)
    log.propagate = False
    try:
        yield
    finally:
        log.removeHandler(handler)
        log.propagate = propagate


class _ListHandler(logging.Handler):
    def __init__(self, records: list[logging.LogRecord]) -> None:
        super().__init__(logging.WARNING)
        self.records = records

    def emit(self, record: logging.LogRecord) -> None:
        self.records.append(record)


def _duplicates(records: list[logging.LogRecord], text: _Text) -> tuple[DbcProblem, ...]:
    """Problems from cantools' "Overwriting message" warnings (other warnings: as they are)."""
    problems: dict[str, DbcProblem] = {}
    for record in records:
        message = record.getMessage()
        if match := re.match(r"Overwriting message '(\S+)' with '(\S+)' in the name to message", message):
            name = match.group(2)
            index = text.message_line(name, last=True)
            problems.setdefault(message, DbcProblem(
                "duplicate-name", None if index is None else index + 1,
                f"DBC message name {name} is defined twice", "the last definition is used"))
        elif match := re.match(r"Overwriting message '(\S+)' with '(\S+)' in the frame id .* "
                               r"ids 0x([0-9a-f]+)", message):
            first, second, frame_id = match.groups()
            if first == second:
                continue  # the same message twice: said above
            index = text.message_line(second, last=True)
            problems.setdefault(message, DbcProblem(
                "duplicate-id", None if index is None else index + 1,
                f"DBC frame ID 0x{int(frame_id, 16) & ~_EXTENDED:X} is defined by messages {first} and "
                f"{second}",
                "each is decoded where a signal map names it"))
        else:
            reason = f"cantools: {_one_line(Exception(message))}"
            problems.setdefault(message, DbcProblem("cantools", None, reason, "noted"))
    return tuple(problems.values())


class _Refused(Exception):
    def __init__(self, cause: BaseException) -> None:
        super().__init__(str(cause))
        self.cause = cause


def _read(path: Path, encoding: str) -> str:
    try:
        with path.open(encoding=encoding, errors="replace") as f:  # as cantools.database.load_file
            return f.read()
    except FileNotFoundError as err:
        raise DbcError(f"{path}: no such DBC file") from err
    except IsADirectoryError as err:
        raise DbcError(f"{path}: is a directory, not a DBC file") from err
    except OSError as err:
        raise DbcError(f"{path}: cannot read DBC file: {err.strerror or err}") from err


def _checked(loaded: LoadedDbc) -> LoadedDbc:
    if not hasattr(loaded.database, "messages"):
        raise DbcError(f"{loaded.path}: not a CAN database")
    if not loaded.database.messages:
        raise DbcError(f"{loaded.path}: defines no CAN messages (no BO_ statement); is it a DBC file?")
    return loaded


def _one_line(err: BaseException) -> str:
    return " ".join(str(err).split()).rstrip(".")


# --- lenient loading ---------------------------------------------------------------------------


class _Text:
    """The file's lines, repaired in place; a dropped statement leaves blank lines behind so that
    line numbers stay those of the file."""

    def __init__(self, text: str) -> None:
        self.lines = text.splitlines(keepends=True) or [""]

    def source(self) -> str:
        return "".join(self.lines)

    def starts(self) -> list[int]:
        """0-based indexes of the lines that start a statement."""
        return [i for i, line in enumerate(self.lines) if _STATEMENT.match(line)]

    def statement_at(self, index: int) -> int | None:
        """The statement that holds line ``index``: the nearest statement start at or before it."""
        for i in range(min(index, len(self.lines) - 1), -1, -1):
            if _STATEMENT.match(self.lines[i]):
                return i
        return None

    def keyword(self, index: int) -> str:
        match = _STATEMENT.match(self.lines[index])
        return match.group("kw") if match else ""

    def end_of(self, start: int) -> int:
        """The last line of the statement starting at ``start`` (a ``BO_``: with its ``SG_`` lines)."""
        kw = self.keyword(start)
        if kw == "BO_":
            end = start
            while end + 1 < len(self.lines) and (
                _SIGNAL.match(self.lines[end + 1]) or not self.lines[end + 1].strip()
            ):
                end += 1
            while end > start and not self.lines[end].strip():
                end -= 1
            return end
        if kw not in _SEMICOLON:
            return start
        quoted = False
        for i in range(start, len(self.lines)):
            if i > start and not quoted and _STATEMENT.match(self.lines[i]):
                return i - 1  # the ';' is missing: the statement ends before the next one
            line = self.lines[i]
            j = 0
            while j < len(line):
                char = line[j]
                if char == "\\" and quoted:
                    j += 2
                    continue
                if char == '"':
                    quoted = not quoted
                elif char == ";" and not quoted:
                    return i
                j += 1
        return len(self.lines) - 1

    def blank(self, first: int, last: int) -> None:
        for i in range(first, last + 1):
            self.lines[i] = "\n" if self.lines[i].endswith("\n") else ""

    def message_line(self, name: str, last: bool = False) -> int | None:
        """0-based line of the (first, or ``last``) ``BO_`` statement of message ``name``."""
        found = None
        for i, line in enumerate(self.lines):
            match = _MESSAGE.match(line)
            if match and match.group("name") == name:
                if not last:
                    return i
                found = i
        return found

    def message_of(self, index: int) -> tuple[str, int] | None:
        """The message (name, frame ID) whose ``BO_`` block holds line ``index``."""
        for i in range(index, -1, -1):
            match = _MESSAGE.match(self.lines[i])
            if match:
                return match.group("name"), int(match.group("id"))
            if not _SIGNAL.match(self.lines[i]) and self.lines[i].strip():
                return None
        return None


@dataclass
class _Repairs:
    text: _Text
    quotes_checked: bool = False
    problems: list[DbcProblem] = field(default_factory=list)
    dropped_messages: dict[str, int] = field(default_factory=dict)
    dropped_signals: dict[tuple[str, str], int] = field(default_factory=dict)

    def add(self, kind: str, index: int | None, reason: str, action: str) -> None:
        self.problems.append(DbcProblem(kind, None if index is None else index + 1, reason, action))


def _load_lenient(path: Path, text: str, load: Callable[[str], Any]) -> LoadedDbc:
    repairs = _Repairs(_Text(text))
    seen: set[str] = set()
    for _ in range(MAX_REPAIRS):
        try:
            database = load(repairs.text.source())
            break
        except _Refused as refused:
            cause = refused.cause
        signature = f"{type(cause).__name__}: {cause}"
        if signature in seen or not _repair(repairs, cause):
            raise DbcError(_failure(path, repairs.text, cause)) from cause
        seen.add(signature)
    else:
        first = repairs.problems[0]
        raise DbcError(f"{path}:{first.line}: more than {MAX_REPAIRS} problems, the first: {first.reason}; "
                       "not loaded")
    _strict_problems(repairs, database)
    loaded = LoadedDbc(path, database, lenient=True, problems=tuple(repairs.problems),
                       dropped_messages=repairs.dropped_messages, dropped_signals=repairs.dropped_signals)
    for line in loaded.warnings():
        logger.debug("%s", line)
    return loaded


def _failure(path: Path, text: _Text, cause: BaseException) -> str:
    line = getattr(cause, "line", None)
    if not isinstance(line, int):
        named = re.search(r"in message (\S+?)\.?$", str(cause))
        index = text.message_line(named.group(1)) if named else None
        line = None if index is None else index + 1
    where = f"{path}:{line}" if line else str(path)
    return f"{where}: unreadable DBC file: {_one_line(cause)}"


def _strict_problems(repairs: _Repairs, database: Any) -> None:
    """What strict loading would refuse in the loaded database, one problem per message."""
    from cantools.database.errors import Error

    for message in database.messages:
        try:
            message.refresh(strict=True)
        except Error as err:
            index = repairs.text.message_line(message.name)
            repairs.add("strict", index, f"DBC strict check failed ({_one_line(err)})",
                        "loaded without the strict checks")
        finally:
            message.refresh(strict=False)


def _repair(repairs: _Repairs, cause: BaseException) -> bool:
    """Repair what ``cause`` names; False when there is nothing this module knows how to repair."""
    message = str(cause)
    line = getattr(cause, "line", None)
    if isinstance(line, int) and hasattr(cause, "column"):  # the grammar (textparser.ParseError)
        return _repair_syntax(repairs, line - 1, int(cause.column) - 1, message)
    if re.match(r"(Standard|Extended) frame id 0x[0-9a-fA-F]+ is more than (11|29) bits", message):
        return _repair_frame_ids(repairs)
    if match := re.match(r"unused (VAL_|SIG_VALTYPE_) entries in DBC:\s*(.*)", message, re.S):
        return _drop_unused(repairs, match.group(1), match.group(2))
    if match := re.match(r"The signal (\S+) length (-?\d+) is not greater than 0 in message (\S+?)\.$",
                         message):
        return _drop_signal(repairs, match.group(3), match.group(1), f"length {match.group(2)}")
    return False


def _repair_syntax(repairs: _Repairs, index: int, column: int, message: str) -> bool:
    text = repairs.text
    if not 0 <= index < len(text.lines):
        return False
    if not repairs.quotes_checked:  # a string left open swallows what follows: the parser errs later
        repairs.quotes_checked = True
        if _repair_quotes(repairs):
            return True
    line = text.lines[index]
    if re.match(r"[-+]?\.\d", line[column:]):
        return _repair_fractions(repairs)
    start = text.statement_at(index)
    if start is None:
        return False
    if index > text.end_of(start):  # a line that belongs to no statement
        if not text.lines[index].strip():
            return False
        text.blank(index, index)
        repairs.add("syntax", index, _syntax_reason(message), "text outside any statement ignored")
        return True
    if start == index and not line[:column].strip():  # the error is at a statement's first word
        previous = text.statement_at(index - 1) if index else None
        kind = text.keyword(previous) if previous is not None else ""
        if previous is not None and kind in _COMPLETE and not _COMPLETE[kind].match(text.lines[previous]):
            return _drop_statement(repairs, previous, "incomplete DBC statement (it ends too early)")
        if previous is not None and text.keyword(previous) in _SEMICOLON:
            last = max(i for i in range(previous, index) if text.lines[i].strip())
            if not text.lines[last].rstrip().endswith(";"):
                body = text.lines[last].rstrip("\r\n")
                text.lines[last] = body + ";" + text.lines[last][len(body):]
                kw = text.keyword(previous)
                repairs.add("semicolon", last, f"DBC statement {kw} lacks its closing ';'", "';' added")
                return True
    return _drop_statement(repairs, start, _syntax_reason(message))


def _syntax_reason(message: str) -> str:
    """``Invalid syntax at line 211, column 13: "CM_ SG_ 304 >>!<<"..."`` -> a short reason."""
    found = re.search(r'column (\d+): "(.*)"$', message.strip(), re.S)
    if not found:
        return f"invalid DBC syntax ({_one_line(Exception(message))})"
    before, _, after = found.group(2).partition(">>!<<")
    context = " ".join(f"{before}>>>{after}".split())
    if len(context) > 70:
        context = context[:67] + "..."
    return f"invalid DBC syntax at column {found.group(1)} ({context})"


def _drop_statement(repairs: _Repairs, start: int, reason: str) -> bool:
    text = repairs.text
    kw = text.keyword(start)
    end = text.end_of(start)
    if kw == "BO_":
        match = _MESSAGE.match(text.lines[start])
        name = match.group("name") if match else "?"
        signals = sum(1 for i in range(start + 1, end + 1) if _SIGNAL.match(text.lines[i]))
        repairs.dropped_messages[name] = start + 1
        text.blank(start, end)
        repairs.add("syntax", start, reason, f"message {name} and its {signals} signals ignored")
        return True
    if kw == "SG_":
        owner = text.message_of(start)
        match = _SIGNAL.match(text.lines[start])
        name = match.group("name") if match else "?"
        if owner:
            repairs.dropped_signals[(owner[0], name)] = start + 1
        text.blank(start, end)
        where = f" of message {owner[0]}" if owner else ""
        repairs.add("syntax", start, reason, f"signal {name}{where} ignored")
        return True
    if kw in ("VERSION", "NS_", "BS_", "BU_", ""):
        return False  # the file's header: nothing sensible is left without it
    text.blank(start, end)
    what = "comment" if kw == "CM_" else f"{kw} statement"
    repairs.add("syntax", start, reason, f"{what} ignored")
    return True


def _repair_quotes(repairs: _Repairs) -> bool:
    """One-line statements (a ``BO_`` or ``SG_`` line) with an odd number of ``"`` are ignored."""
    text = repairs.text
    odd = [i for i, line in enumerate(text.lines)
           if (_SIGNAL.match(line) or _MESSAGE.match(line)) and line.count('"') % 2]
    for i in odd:
        if not text.lines[i].strip():
            continue  # blanked with its message
        _drop_statement(repairs, i, "DBC string that does not end (an odd number of '\"')")
    return bool(odd)


def _repair_fractions(repairs: _Repairs) -> bool:
    text = repairs.text
    fixed = []
    for i, line in enumerate(text.lines):
        if _SIGNAL.match(line):
            new = _BARE_FRACTION.sub(r"\g<1>0.", line)
            if new != line:
                text.lines[i] = new
                fixed.append(i)
    if not fixed:
        return False
    for i in fixed:
        repairs.add("fraction", i, "DBC number without its leading digit ('.25')",
                    "read with a leading zero ('0.25')")
    return True


def _repair_frame_ids(repairs: _Repairs) -> bool:
    """In one pass: a message whose ID has 12..29 bits but no extended flag becomes extended (bit 31
    set, here and in every statement that refers to it); one whose ID has more than 29 bits is
    ignored."""
    text = repairs.text
    wrong: set[int] = set()
    too_long: list[tuple[int, str, int]] = []
    for i, line in enumerate(text.lines):
        match = _MESSAGE.match(line)
        if not match:
            continue
        dbc_id, name = int(match.group("id")), match.group("name")
        frame_id = dbc_id & ~_EXTENDED
        if frame_id >= 1 << 29:
            too_long.append((i, name, frame_id))
        elif not dbc_id & _EXTENDED and frame_id > 0x7FF:
            wrong.add(dbc_id)
            repairs.add("standard-id", i, f"DBC frame ID 0x{frame_id:X} of message {name} has more than "
                        "11 bits but is not marked extended (bit 31)", "read as a 29-bit extended ID")

    def extend(match: re.Match[str]) -> str:
        frame = int(match.group("id"))
        if frame not in wrong:
            return match.group(0)
        return f"{match.group('kw')}{match.group('gap')}{frame | _EXTENDED}"

    if wrong:
        for i, line in enumerate(text.lines):
            text.lines[i] = _ID_REFERENCE.sub(extend, line)
    for _, name, frame_id in too_long:
        _drop_message(repairs, name, f"DBC frame ID 0x{frame_id:X} of message {name} has more than 29 bits")
    return bool(wrong or too_long)


def _drop_message(repairs: _Repairs, name: str, reason: str) -> bool:
    text = repairs.text
    index = text.message_line(name)
    if index is None:
        return False
    end = text.end_of(index)
    signals = sum(1 for i in range(index + 1, end + 1) if _SIGNAL.match(text.lines[i]))
    text.blank(index, end)
    repairs.dropped_messages[name] = index + 1
    repairs.add("message", index, reason, f"message {name} and its {signals} signals ignored")
    return True


def _drop_signal(repairs: _Repairs, message: str, signal: str, reason: str) -> bool:
    text = repairs.text
    index = text.message_line(message)
    if index is None:
        return False
    for i in range(index + 1, text.end_of(index) + 1):
        match = _SIGNAL.match(text.lines[i])
        if match and match.group("name") == signal:
            text.blank(i, i)
            repairs.dropped_signals[(message, signal)] = i + 1
            repairs.add("signal", i, f"DBC signal {signal} of message {message} has {reason}",
                        "signal ignored")
            return True
    return False


def _drop_unused(repairs: _Repairs, keyword: str, listing: str) -> bool:
    """``VAL_ 715 Sig`` entries cantools found no signal for: those statements are ignored."""
    text = repairs.text
    wanted = {tuple(entry.split()[1:3]) for entry in listing.strip().splitlines() if entry.split()}
    done = False
    for start in text.starts():
        if text.keyword(start) != keyword:
            continue
        fields = text.lines[start].split()
        if tuple(fields[1:3]) in wanted:
            end = text.end_of(start)
            text.blank(start, end)
            repairs.add(f"unused-{keyword}", start, f"DBC {keyword} for signal {fields[2]} of frame "
                        f"{fields[1]}, which no message defines", "ignored")
            done = True
    return done
