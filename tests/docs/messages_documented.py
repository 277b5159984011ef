#!/usr/bin/python3
"""Every message tetfront can print to a user has an entry in docs/messages.md, and every entry
there still matches a message in the code.

Usage: messages_documented.py SOURCE_DIR          check (exit 0: all documented, 1: not)
       messages_documented.py SOURCE_DIR --list   print each message found, with its key

What counts as a message. The script reads lib/ and app/ (*.cpp, *.hpp; comments dropped) and
takes the message argument of each call of a "sink":

  InputError(where, MESSAGE, hint)           exit 2
  WriteError(target, MESSAGE)                exit 2 (io/atomic_file: an InputError)
  error_at(file, line, column, MESSAGE, ..)  exit 2 (coastal text files)
  feature_error(file, feature, MESSAGE, ..)  exit 2 (coastal vector files)
  fail(MESSAGE, ..)                          exit 2 (the mesh readers' cursors, shape lambdas)
  reader.fail(mark, MESSAGE, hint)           exit 2 (any fail( call in lib/deck: the deck reader)
  fail_at(position, MESSAGE)                 exit 2 (the .vtu reader)
  bad(MESSAGE)                               exit 2 (surface/remesh's option check)
  MeshingError(MESSAGE)                      exit 3
  NotImplementedError(MESSAGE)               exit 5
  DifferenceError(MESSAGE)                   exit 7
  spdlog::warn(MESSAGE, ..)                  a warning ([warning] on stderr), exit code unchanged
  warnings.push_back(MESSAGE)                a warning (deck_warnings: run logs, validate prints)
  const std::string note|why = MESSAGE;      a warning (the text a spdlog::warn("{}", ..) logs)

InternalError (exit 4) is a bug report, not a message for the user to act on: not collected.

The fixed text of a message. The MESSAGE expression is split at top-level `+` (concatenation)
and at a top-level `cond ? A : B` into its alternatives A and B (each its own message). In each
piece: a string literal is fixed text; fmt::format("...", args) gives its format string split at
the {} fields (the args are variable); std::string("...") and x.message_or("...") give their
literal; anything else (a variable, a call) is a variable part. The fixed pieces, whitespace
collapsed and trimmed, are the message's fragments.

The key rule. A message's key is its longest fragment when that has at least 12 characters
(long enough not to occur by chance in another entry); otherwise the key is all its fragments in
order, each of them required, with anything in between (so `empty tag` or `expected … (…), got
'…'` must appear whole, placeholders free). A message is documented when its key occurs in the
message text of an entry of docs/messages.md: an entry is a `###` heading whose code span(s)
hold the message as the user sees it, variable parts written as `…` or a placeholder word. Only
the headings' code spans are searched, never the explanations, so a message mentioned in passing
does not count as documented. Several messages may share one entry (same key or one code span
each).

Stale entries. Each code span of an entry heading must match the key of at least one message in
the code, unless the heading carries `<!-- generic -->` (an entry for a family of messages whose
text comes from elsewhere: a library's own message, a system error).

Pass-through sites. A sink call whose message has no fixed text at all (it forwards a message
made elsewhere, e.g. `throw InputError(where, error.message(), error.hint())`) must be listed in
PASS_THROUGH below, with where the text comes from; an unlisted one fails the test, so that a
new wrapper cannot hide its messages.
"""

import re
import sys
from pathlib import Path

MIN_KEY = 12

# (regex matching the call up to its '(', index of the message argument or None = see below,
#  kind). Order matters only for reporting.
SINKS = [
    (r"\bInputError\s*\(", 1, "exit 2"),
    (r"\bWriteError\s*\(", 1, "exit 2"),
    (r"\berror_at\s*\(", 3, "exit 2"),
    (r"\bfeature_error\s*\(", 2, "exit 2"),
    (r"\bfail_at\s*\(", 1, "exit 2"),
    (r"\bfail\s*\(", "fail", "exit 2"),
    (r"\bbad\s*\(", 0, "exit 2"),
    (r"\bMeshingError\s*\(", 0, "exit 3"),
    (r"\bNotImplementedError\s*\(", 0, "exit 5"),
    (r"\bDifferenceError\s*\(", 0, "exit 7"),
    (r"\bspdlog::warn\s*\(", 0, "warning"),
    (r"\bwarnings\.push_back\s*\(", 0, "warning"),
]
# `const std::string note = ...;` / `why = ...;`: the text of a spdlog::warn("{}", note).
ASSIGNMENT_SINKS = [
    (r"const std::string (?:note|why)\s*=", "warning", ("lib/sizing/sizing_field.cpp", "lib/pipeline/seabed_remesh.cpp")),
    (r"const std::string message\s*=", "exit 2", ("lib/deck/parse_sizing.cpp",)),
]

# Sink calls that forward a message made elsewhere: (file, regex on the call's text, where the
# text comes from). Each must still exist (a stale line here fails too).
PASS_THROUGH = [
    ("lib/deck/detail/yaml_reader.cpp", r"InputError\(std::move\(where\), std::move\(message\)", "Reader::fail itself"),
    ("lib/deck/detail/yaml_reader.cpp", r"fail\(mark_of\(entry\), std::move\(message\)", "Reader::fail overload"),
    ("lib/deck/detail/yaml_reader.cpp", r"fail\(yaml_mark, std::move\(message\)", "Reader::fail overload"),
    ("lib/io/detail/text_cursor.cpp", r"InputError\(std::move\(where\), std::move\(message\)\)", "TextCursor/BinaryCursor::fail"),
    ("lib/io/detail/text_cursor.cpp", r"fail\(fmt_expected\(", "fmt_expected's format, in TEMPLATES"),
    ("lib/io/detail/text_cursor.hpp", r"fail\(fmt_expected\(", "fmt_expected's format, in TEMPLATES"),
    ("lib/io/read_msh.cpp", r"fail\(missing_node\(", "missing_node's format, in TEMPLATES"),
    ("lib/io/read_ply.cpp", r"fail\(std::move\(message\), element\)", "read_ply's fail"),
    ("lib/io/read_vtu.cpp", r"fail\(std::move\(message\)\)", "read_vtu's fail_at"),
    ("lib/surface/remesh.cpp", r"InputError\(\{\}, \"remesh: \" \+ what\)", "the bad lambda: its calls carry the text"),
    ("lib/deck/parse_sizing.cpp", r"fail\(\*default_entry, message, hint\)", "message, collected as an assignment"),
    ("lib/deck/parse_sizing.cpp", r"message \+ \" \(the default when", "message, collected as an assignment"),
    ("lib/io/atomic_file.cpp", r"InputError\(location_in\(target\.string\(\)\), std::move\(message\)\)", "WriteError itself"),
    ("lib/coastal/detail/ogr_outline.cpp", r"InputError\(std::move\(where\), std::move\(message\)", "feature_error itself"),
    ("lib/coastal/detail/text_fields.cpp", r"InputError\(std::move\(where\), std::move\(message\)", "error_at itself"),
    ("lib/pipeline/stages.cpp", r"InputError\(where, error\.message\(\), error\.hint\(\)\)", "a surface stage's InputError, located in the deck"),
    ("lib/deck/parse_deck.cpp", r"InputError\(location_in\(o\.text\(\)\), e\.message\(\)", "a YAML error in a --set value"),
    ("lib/deck/parse_deck.cpp", r"InputError\(location_in\(o\.text\), e\.message\(\), e\.hint\(\)\)", "a deck error located in its --set"),
    ("lib/surface/shapes.cpp", r"InputError\(detail::at_element\(shape_index\), fmt::format\(\"shape \{\}: \{\}\"", "shapes.cpp's fail lambda"),
    ("lib/surface/shapes_sized.cpp", r"InputError\(detail::at_element\(shape_index\), fmt::format\(\"shape \{\}: \{\}\"", "shapes_sized.cpp's fail lambda"),
    ("lib/sizing/sizing_field.cpp", r"spdlog::warn\(\"\{\}\", note\)", "note, collected as an assignment"),
    ("lib/pipeline/seabed_remesh.cpp", r"spdlog::warn\(\"surface: \{\}\", why\)", "why, collected as an assignment"),
    ("lib/pipeline/run.cpp", r"spdlog::warn\(\"\{\}\", warning\)", "deck_warnings: warnings.push_back"),
]
# fmt_expected(what, token, kind) builds "expected {} ({}), got '{}{}'": collected as a message.
TEMPLATES = [
    ("lib/io/detail/text_cursor.cpp", r"fmt::format\(\"expected \{\} \(\{\}\), got", "exit 2"),
    ("lib/io/read_msh.cpp", r"fmt::format\(\"\{\} \{\} refers to node", "exit 2"),
]


# ---------------------------------------------------------------------------------------------
# C++ lexing: comments out, string literals found.

def strip_comments(text):
    """The text with comments replaced by spaces (newlines kept); literals untouched."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "R" and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if m:
                end = text.find(")" + m.group(1) + '"', i)
                end = n if end < 0 else end + len(m.group(1)) + 2
                out.append(text[i:end])
                i = end
            else:
                out.append(c)
                i += 1
        elif c == '"' or (c == "'" and not (i > 0 and text[i - 1].isalnum())):
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def mask_literals(text):
    """Same length; the contents of string and char literals replaced by '_' (so that regexes and
    bracket matching do not see them)."""
    return re.sub(r'"(?:[^"\\\n]|\\.)*"|\'(?:[^\'\\\n]|\\.)*\'',
                  lambda m: m.group(0)[0] + "_" * (len(m.group(0)) - 2) + m.group(0)[-1], text)


def matching_paren(masked, open_at):
    depth = 0
    for k in range(open_at, len(masked)):
        ch = masked[k]
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
            if depth == 0:
                return k
    return -1


def split_top(masked, start, end, separators):
    """Split [start, end) at top-level separator characters; returns (begin, end) spans."""
    spans, depth, begin = [], 0, start
    k = start
    while k < end:
        ch = masked[k]
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif depth == 0 and ch in separators:
            if ch == ":" and (masked[k - 1:k + 1] == "::" or masked[k:k + 2] == "::"):
                k += 1
                continue
            spans.append((begin, k))
            begin = k + 1
        k += 1
    spans.append((begin, end))
    return spans


ESCAPES = {"n": "\n", "t": "\t", '"': '"', "'": "'", "\\": "\\", "?": "?"}


def literal_value(token):
    if token.startswith('R"'):
        m = re.match(r'R"([^(\s]*)\((.*)\)\1"$', token, re.S)
        return m.group(2) if m else ""
    body = token[1:-1]
    return re.sub(r"\\(.)", lambda m: ESCAPES.get(m.group(1), "\\" + m.group(1)), body)


LITERAL = re.compile(r'R"([^(\s]*)\(.*?\)\1"|"(?:[^"\\\n]|\\.)*"', re.S)


def literals_in(text, start, end):
    """The string literals in text[start:end], adjacent ones joined, as (value) list."""
    values, last_end = [], None
    for m in LITERAL.finditer(text, start, end):
        if last_end is not None and text[last_end:m.start()].strip() == "":
            values[-1] += literal_value(m.group(0))
        else:
            values.append(literal_value(m.group(0)))
        last_end = m.end()
    return values


def split_format(fmt_text):
    """A fmt format string's fixed pieces: split at {..} fields, {{ and }} as braces."""
    pieces, cur, k = [], [], 0
    while k < len(fmt_text):
        if fmt_text.startswith("{{", k) or fmt_text.startswith("}}", k):
            cur.append(fmt_text[k])
            k += 2
        elif fmt_text[k] == "{":
            close = fmt_text.find("}", k)
            close = len(fmt_text) - 1 if close < 0 else close
            pieces.append("".join(cur))
            cur = []
            k = close + 1
        else:
            cur.append(fmt_text[k])
            k += 1
    pieces.append("".join(cur))
    return pieces


def with_fields(pieces):
    """Pieces of a format string with None (a variable part) where each field was."""
    out = []
    for k, piece in enumerate(pieces):
        if k:
            out.append(None)
        out.append(piece)
    return out


def clean(fragment):
    return " ".join(fragment.split())


class Message:
    def __init__(self, file, line, kind, raw, hint=""):
        self.file, self.line, self.kind, self.hint = file, line, kind, hint
        self.display = " ".join(re.sub("…+", "…", "".join("…" if p is None else p for p in raw)).split())
        fragments = [p for p in raw if p is not None]
        self.fragments = [f for f in (clean(x) for x in fragments) if f]
        longest = max(self.fragments, key=len) if self.fragments else ""
        self.key = [longest] if len(longest) >= MIN_KEY else list(self.fragments)

    def shown(self):
        return " … ".join(self.fragments)

    def matches(self, text):
        """Does the key occur in `text` (an entry's code span, whitespace collapsed)?"""
        at = 0
        for piece in self.key:
            found = text.find(piece, at)
            if found < 0:
                return False
            at = found + len(piece)
        return True


def fixed_pieces(text, masked, start, end, is_format=False):
    """The fixed text of the expression text[start:end], as a list of alternatives, each a list
    of fragments (None as a fragment: a variable part)."""
    # Alternatives of a top-level ternary: drop the condition.
    spans = split_top(masked, start, end, "?")
    if len(spans) > 1:
        alternatives = []
        for (b, e) in spans[1:]:
            for (b2, e2) in split_top(masked, b, e, ":"):
                alternatives.extend(fixed_pieces(text, masked, b2, e2, is_format))
        return alternatives
    fragments = []
    for (b, e) in split_top(masked, start, end, "+"):
        piece = text[b:e].strip()
        pm = masked[b:e].strip()
        offset = b + (len(text[b:e]) - len(text[b:e].lstrip()))
        m = re.match(r"(?:fmt::format|std::string|[\w.\->]*message_or)\s*\(", pm)
        if m:
            open_at = offset + m.end() - 1
            close = matching_paren(masked, open_at)
            first = split_top(masked, open_at + 1, close, ",")[0]
            values = literals_in(text, first[0], first[1])
            if pm.startswith("fmt::format"):
                for v in values:
                    fragments.extend(with_fields(split_format(v)))
            else:
                fragments.extend(values)
            if "message_or" in pm:
                fragments.append(None)
        elif LITERAL.fullmatch(piece) or re.fullmatch(r'(\s*"(?:[^"\\\n]|\\.)*"\s*)+', piece):
            for v in literals_in(text, b, e):
                fragments.extend(with_fields(split_format(v)) if is_format else [v])
        else:
            fragments.append(None)
    return [fragments]


def collect(root):
    messages, passthrough_hits, unlisted = [], {i: 0 for i in range(len(PASS_THROUGH))}, []
    files = sorted(p for d in ("lib", "app") for p in (root / d).rglob("*") if p.suffix in (".cpp", ".hpp"))
    for path in files:
        rel = path.relative_to(root).as_posix()
        text = strip_comments(path.read_text(encoding="utf-8", errors="replace"))
        masked = mask_literals(text)
        line_of = lambda pos: text.count("\n", 0, pos) + 1

        def add(kind, pos, start, end, call_text, is_format=False, hint=""):
            for i, (pfile, pregex, _) in enumerate(PASS_THROUGH):
                if pfile == rel and re.search(pregex, call_text):
                    passthrough_hits[i] += 1
                    return
            alternatives = fixed_pieces(text, masked, start, end, is_format)
            any_fixed = False
            for alt in alternatives:
                frags = [f for f in alt if f is not None and clean(f)]
                if frags:
                    any_fixed = True
                    messages.append(Message(rel, line_of(pos), kind, alt, hint))
            if not any_fixed:
                unlisted.append(f"{rel}:{line_of(pos)}: {' '.join(call_text.split())[:160]}")

        for regex, arg_index, kind in SINKS:
            for m in re.finditer(regex, masked):
                open_at = m.end() - 1
                close = matching_paren(masked, open_at)
                if close < 0:
                    continue
                args = split_top(masked, open_at + 1, close, ",")
                if len(args) == 1 and masked[args[0][0]:args[0][1]].strip() == "":
                    continue  # a call without arguments: a factory, its body scanned itself
                call_text = text[m.start():close + 1]
                # Parameter lists of declarations: `std::string message` as an argument.
                if any(re.match(r"\s*(const\s+)?(std::\w+|InputLocation|YAML::Mark|DeckMark|Entry)\b[\w:<>&\s]*\s\w+\s*(=.*)?$",
                                masked[b:e]) for (b, e) in args):
                    continue
                if arg_index == "fail":
                    index = 1 if rel.startswith("lib/deck/") else 0
                else:
                    index = arg_index
                if index >= len(args):
                    continue
                b, e = args[index]
                hint = ""
                if kind == "exit 2" and index + 1 < len(args):
                    hint = " … ".join(x.display for x in [Message(rel, 0, kind, alt) for alt in
                                      fixed_pieces(text, masked, args[index + 1][0], args[index + 1][1])] if x.fragments)
                add(kind, m.start(), b, e, call_text, regex.startswith(r"\bspdlog"), hint)
        for regex, kind, only in ASSIGNMENT_SINKS:
            if rel not in only:
                continue
            for m in re.finditer(regex, masked):
                end = masked.find(";", m.end())
                add(kind, m.start(), m.end(), end, text[m.start():end])
        for tfile, regex, kind in TEMPLATES:
            if tfile != rel:
                continue
            for m in re.finditer(regex, text):
                open_at = m.start() + len("fmt::format")
                close = matching_paren(masked, open_at)
                add(kind, m.start(), m.start(), close + 1, text[m.start():close + 1])
    stale_passthrough = [PASS_THROUGH[i] for i, hits in passthrough_hits.items() if hits == 0]
    return messages, unlisted, stale_passthrough


# ---------------------------------------------------------------------------------------------
# docs/messages.md: entries.

def code_spans(line):
    spans, k = [], 0
    while True:
        m = re.compile(r"(`+)").search(line, k)
        if not m:
            return spans
        fence = m.group(1)
        close = re.compile(r"(?<!`)" + re.escape(fence) + r"(?!`)").search(line, m.end())
        if not close:
            return spans
        spans.append(clean(line[m.end():close.start()]))
        k = close.end()


def read_entries(doc):
    entries = []
    for number, line in enumerate(doc.read_text(encoding="utf-8").splitlines(), 1):
        if line.startswith("### "):
            spans = code_spans(line)
            if spans:
                entries.append((number, spans, "<!-- generic -->" in line))
    return entries


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    root = Path(argv[1])
    messages, unlisted, stale_passthrough = collect(root)
    if "--list" in argv:
        for msg in messages:
            print(f"{msg.file}:{msg.line}\t{msg.kind}\t{' … '.join(msg.key)}\t|| {msg.display}\t|| {msg.hint}")
        print(f"{len(messages)} messages", file=sys.stderr)
        return 0
    doc = root / "docs" / "messages.md"
    entries = read_entries(doc)
    failures = []
    undocumented = [m for m in messages if not any(m.matches(s) for (_, spans, _) in entries for s in spans)]
    for m in undocumented:
        failures.append(f"{m.file}:{m.line}: undocumented {m.kind} message: \"{m.shown()}\" "
                        f"(docs/messages.md needs an entry heading whose code span holds \"{' … '.join(m.key)}\")")
    for (number, spans, generic) in entries:
        if generic:
            continue
        for s in spans:
            if not any(m.matches(s) for m in messages):
                failures.append(f"docs/messages.md:{number}: stale entry `{s}`: no message in the code has its text "
                                f"(update it, remove it, or mark the heading <!-- generic -->)")
    for u in unlisted:
        failures.append(f"{u}: a message without fixed text: list the call in PASS_THROUGH of {Path(__file__).name} "
                        f"with where its text comes from, or make the text literal")
    for (pfile, pregex, why) in stale_passthrough:
        failures.append(f"{pfile}: PASS_THROUGH entry /{pregex}/ ({why}) matches no call any more: remove it")
    for f in failures:
        print(f)
    documented = len(messages) - len(undocumented)
    print(f"{len(messages)} messages in lib/ and app/, {documented} documented; {len(entries)} entries in docs/messages.md; "
          f"{len(failures)} problem(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
