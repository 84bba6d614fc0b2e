#!/usr/bin/env python3
"""Check the slide files in slides/ against the lecture text.

Usage: python3 scripts/slides_check.py [SEED_FILE] [SLIDES_DIR]

Every line of the lecture text that starts with "## " or "### " is one slide.
For each slide there must be exactly one file slides/NNN-slug.md (NNN = 0-based
position of the heading) with a YAML front matter block

    ---
    n: 25
    number: 25          (optional: the number printed on the slide)
    title: Gouraud Shading
    section: Polygon rendering
    widgets: []
    ---

followed by a non-empty Markdown body whose $...$ / $$...$$ math delimiters
are balanced and which ends with a non-empty "## Notes" section (the lecturer's
notes, shown only in the presenter view); the widgets list names at least one
registered widget. Prints every problem found and exits 1, or prints
"<count> slides OK" and exits 0. Standard library only.
"""

import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_SEED = "/work/shared/seeds/000_7809bcffeea0c6ae.txt"
DEFAULT_SLIDES = os.path.join(ROOT, "slides")
EXPECTED_COUNT = 133

SECTIONS = [
    "Introduction",
    "Illumination models",
    "Polygon rendering",
    "Ray tracing",
    "Radiosity",
    "Environment mapping",
    "Texture mapping",
    "Bump mapping",
    "Multitexturing",
]
# Widgets that actually exist: the ids registered in the front end's widget registry.
def _registered_widgets():
    import os
    import re as _re

    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "web", "src", "ui", "registry.ts")
    with open(path, encoding="utf-8") as f:
        text = f.read()
    block = text[text.index("export const registry"):]
    block = block[: block.index("};")]
    # An entry is `'id': () => import(...)` or a loader made by a helper, `'id': mapping('id')`.
    return set(_re.findall(r"^\s*'([a-z0-9-]+)':\s*(?:\(\)\s*=>\s*import|[a-zA-Z]+\()", block, _re.M))


KNOWN_WIDGETS = _registered_widgets()
REQUIRED_KEYS = ["n", "title", "section", "widgets"]
ALLOWED_KEYS = set(REQUIRED_KEYS) | {"number"}

HEADING_RE = re.compile(r"^#{2,3} ")
FILE_RE = re.compile(r"^(\d{3})-([a-z0-9]+(?:-[a-z0-9]+)*)\.md$")
INT_RE = re.compile(r"^-?[0-9]+$")


class YamlError(Exception):
    pass


def seed_headings(path):
    heads = []
    with open(path, encoding="utf-8") as fh:
        for line in fh:
            line = line.rstrip("\n")
            if HEADING_RE.match(line):
                heads.append(HEADING_RE.sub("", line).strip())
    return heads


def slug(title):
    return re.sub(r"[^a-z0-9]+", "-", title.lower()).strip("-")


# ---------------------------------------------------------------- tiny YAML

_DQ_ESCAPES = {
    "\\": "\\", '"': '"', "/": "/", "n": "\n", "t": "\t", "r": "\r",
    "0": "\0", "a": "\a", "b": "\b", "e": "\x1b", "f": "\f", "v": "\v", " ": " ",
}


def _double_quoted(s, pos):
    """Parse a YAML double-quoted scalar starting at s[pos] == '"'.
    Returns (value, index after the closing quote)."""
    out = []
    i = pos + 1
    while i < len(s):
        c = s[i]
        if c == '"':
            return "".join(out), i + 1
        if c == "\\":
            if i + 1 >= len(s):
                break
            e = s[i + 1]
            if e in _DQ_ESCAPES:
                out.append(_DQ_ESCAPES[e])
                i += 2
                continue
            for letter, width in (("x", 2), ("u", 4), ("U", 8)):
                if e == letter:
                    hexpart = s[i + 2:i + 2 + width]
                    if len(hexpart) != width or not re.fullmatch(r"[0-9A-Fa-f]+", hexpart):
                        raise YamlError("bad \\%s escape in double-quoted string" % letter)
                    out.append(chr(int(hexpart, 16)))
                    i += 2 + width
                    break
            else:
                raise YamlError("invalid escape '\\%s' in double-quoted string" % e)
            continue
        out.append(c)
        i += 1
    raise YamlError("unterminated double-quoted string")


def _single_quoted(s, pos):
    out = []
    i = pos + 1
    while i < len(s):
        c = s[i]
        if c == "'":
            if i + 1 < len(s) and s[i + 1] == "'":
                out.append("'")
                i += 2
                continue
            return "".join(out), i + 1
        out.append(c)
        i += 1
    raise YamlError("unterminated single-quoted string")


_PLAIN_BAD_START = set("-?:,[]{}#&*!|>'\"%@`")


def _plain(s):
    """Validate and return a plain (unquoted) block scalar."""
    if not s:
        return ""
    if s[0] in _PLAIN_BAD_START and not (s[0] in "-?:" and len(s) > 1 and s[1] != " "):
        raise YamlError("plain value %r starts with a YAML indicator; quote it" % s)
    if ": " in s or s.endswith(":"):
        raise YamlError("plain value %r contains ': '; quote it" % s)
    if " #" in s:
        raise YamlError("plain value %r contains ' #' (comment); quote it" % s)
    return s


def _scalar(s):
    s = s.strip()
    if s.startswith('"'):
        val, end = _double_quoted(s, 0)
    elif s.startswith("'"):
        val, end = _single_quoted(s, 0)
    else:
        return _plain(s), False
    rest = s[end:].strip()
    if rest and not rest.startswith("#"):
        raise YamlError("unexpected text after quoted value: %r" % rest)
    return val, True


def _flow_list(s):
    s = s.strip()
    if not (s.startswith("[") and s.endswith("]")):
        raise YamlError("widgets must be a flow list like [] or [a, b]")
    inner = s[1:-1].strip()
    items = []
    i = 0
    while i < len(inner):
        while i < len(inner) and inner[i] == " ":
            i += 1
        if i >= len(inner):
            break
        if inner[i] in "\"'":
            val, i = (_double_quoted if inner[i] == '"' else _single_quoted)(inner, i)
            while i < len(inner) and inner[i] == " ":
                i += 1
            if i < len(inner) and inner[i] != ",":
                raise YamlError("expected ',' in flow list")
        else:
            j = inner.find(",", i)
            j = len(inner) if j < 0 else j
            val = inner[i:j].strip()
            if not val or any(c in val for c in "[]{}"):
                raise YamlError("bad item in flow list: %r" % val)
            i = j
        items.append(val)
        if i < len(inner) and inner[i] == ",":
            i += 1
            if not inner[i:].strip():
                raise YamlError("trailing comma in flow list")
    return items


def parse_front_matter(lines):
    data = {}
    for ln in lines:
        if not ln.strip() or ln.lstrip().startswith("#"):
            continue
        m = re.match(r"^([A-Za-z_][A-Za-z0-9_-]*):(?: (.*))?$", ln)
        if not m:
            raise YamlError("cannot parse front-matter line %r" % ln)
        key, raw = m.group(1), (m.group(2) or "").strip()
        if key in data:
            raise YamlError("duplicate key %r" % key)
        if key == "widgets":
            data[key] = _flow_list(raw)
        else:
            val, quoted = _scalar(raw)
            if not quoted and INT_RE.match(val):
                data[key] = int(val)
            else:
                data[key] = val
    return data


# ---------------------------------------------------------------- body checks

def strip_code(body):
    """Remove fenced code blocks and inline code spans (math there is not math)."""
    out, fence = [], None
    for ln in body.split("\n"):
        m = re.match(r"^\s*(```+|~~~+)", ln)
        if fence is None and m:
            fence = m.group(1)
            out.append("")
            continue
        if fence is not None:
            if ln.strip().startswith(fence):
                fence = None
            out.append("")
            continue
        out.append(re.sub(r"`[^`\n]*`", "", ln))
    return "\n".join(out), fence is not None


def math_problems(body):
    problems = []
    text, open_fence = strip_code(body)
    if open_fence:
        problems.append("unterminated fenced code block")
    text = text.replace("\\$", "")
    mode = None          # None, "$" or "$$"
    start_line = 0
    line = 1
    i = 0
    while i < len(text):
        c = text[i]
        if c == "\n":
            # inline math must not run across a blank line (paragraph break)
            if mode == "$" and text[i + 1:i + 2] == "\n":
                problems.append("inline $ opened on line %d is not closed in its paragraph" % start_line)
                mode = None
            line += 1
            i += 1
            continue
        if c == "$":
            is_double = text[i + 1:i + 2] == "$"
            if mode is None:
                mode, start_line = ("$$" if is_double else "$"), line
            elif mode == "$$":
                if is_double:
                    mode = None
                else:
                    problems.append("single $ inside display math opened on line %d" % start_line)
            else:  # inline
                if is_double:
                    problems.append("$$ inside inline math opened on line %d" % start_line)
                    mode = None
                else:
                    mode = None
            i += 2 if is_double else 1
            continue
        i += 1
    if mode is not None:
        problems.append("unclosed %s opened on line %d" % (mode, start_line))
    return problems


# ---------------------------------------------------------------- main

def check(seed_path, slides_dir):
    problems = []
    heads = seed_headings(seed_path)
    if len(heads) != EXPECTED_COUNT:
        problems.append("seed: expected %d headings, found %d" % (EXPECTED_COUNT, len(heads)))

    names = sorted(f for f in os.listdir(slides_dir) if f.endswith(".md"))
    if len(names) != EXPECTED_COUNT:
        problems.append("slides: expected %d .md files, found %d" % (EXPECTED_COUNT, len(names)))

    by_index = {}
    for name in names:
        m = FILE_RE.match(name)
        if not m:
            problems.append("%s: file name is not NNN-slug.md" % name)
            continue
        by_index.setdefault(int(m.group(1)), []).append(name)

    for idx, files in sorted(by_index.items()):
        if len(files) > 1:
            problems.append("%03d: more than one file: %s" % (idx, ", ".join(files)))
        if idx >= len(heads):
            problems.append("%s: no heading at position %d in the seed" % (files[0], idx))
    for idx in range(len(heads)):
        if idx not in by_index:
            problems.append("%03d: missing file for heading %r (expected %03d-%s.md)"
                            % (idx, heads[idx], idx, slug(heads[idx])))

    for idx, files in sorted(by_index.items()):
        for name in files:
            problems += ["%s: %s" % (name, p) for p in check_file(
                os.path.join(slides_dir, name), idx, heads[idx] if idx < len(heads) else None)]
    return problems, len(heads)


def check_file(path, idx, heading):
    out = []
    name = os.path.basename(path)
    with open(path, encoding="utf-8") as fh:
        text = fh.read()
    lines = text.split("\n")
    if not lines or lines[0] != "---":
        return ["does not start with a '---' front-matter line"]
    try:
        end = lines.index("---", 1)
    except ValueError:
        return ["front matter is not closed by '---'"]
    try:
        fm = parse_front_matter(lines[1:end])
    except YamlError as e:
        return ["front matter: %s" % e]

    for k in REQUIRED_KEYS:
        if k not in fm:
            out.append("missing key %r" % k)
    for k in fm:
        if k not in ALLOWED_KEYS:
            out.append("unknown key %r" % k)

    if "n" in fm:
        if not isinstance(fm["n"], int):
            out.append("n is not an integer: %r" % (fm["n"],))
        elif fm["n"] != idx:
            out.append("n is %d but file/heading position is %d" % (fm["n"], idx))
    if "number" in fm and not isinstance(fm["number"], int):
        out.append("number is not an integer: %r" % (fm["number"],))
    if heading is not None:
        if "title" in fm and fm["title"] != heading:
            out.append("title %r does not match heading %r" % (fm["title"], heading))
        m = FILE_RE.match(name)
        if m and m.group(2) != slug(heading):
            out.append("slug %r should be %r" % (m.group(2), slug(heading)))
    if "section" in fm and fm["section"] not in SECTIONS:
        out.append("unknown section %r" % (fm["section"],))
    if "widgets" in fm:
        if not isinstance(fm["widgets"], list):
            out.append("widgets is not a list")
        else:
            for w in fm["widgets"]:
                if w not in KNOWN_WIDGETS:
                    out.append("unknown widget %r" % w)
            if not fm["widgets"]:
                out.append("no widget: every slide has a live one")

    body = "\n".join(lines[end + 1:])
    if not body.strip():
        out.append("body is empty")
    fence = False
    for ln in lines[end + 1:]:
        if ln.lstrip().startswith("```"):
            fence = not fence
        if not fence and ln.startswith("---"):
            out.append("body line starts with '---': %r" % ln)
    out += math_problems(body)
    parts = re.split(r"^## Notes[ \t]*$", body, flags=re.M)
    if len(parts) != 2 or not parts[1].strip():
        out.append("no lecturer's notes: the body ends with one non-empty '## Notes' section")
    elif not parts[0].strip():
        out.append("the slide text before '## Notes' is empty")
    return out


def main(argv):
    seed = argv[1] if len(argv) > 1 else os.environ.get("ILLUM_SEED", DEFAULT_SEED)
    slides = argv[2] if len(argv) > 2 else DEFAULT_SLIDES
    for p, what in ((seed, "seed file"), (slides, "slides directory")):
        if not os.path.exists(p):
            print("%s not found: %s" % (what, p))
            return 1
    problems, count = check(seed, slides)
    if problems:
        for p in problems:
            print(p)
        print("%d problem(s)" % len(problems))
        return 1
    print("%d slides OK" % count)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
