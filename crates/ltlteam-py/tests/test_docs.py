"""Every example of the docs runs as written.

The fenced ``python`` and ``sh`` blocks of README.md and docs/*.md run in
order, page by page, as a reader would paste them: a page's Python blocks
in one interpreter (so every name a block uses must be defined on the
page), its shell blocks with bash in a scratch folder where ``examples``
and ``testdata`` are the repository's and ``ltlteam`` is on PATH. A line
``expression  # shown`` whose comment shows a value (a literal, or a
``Name(...)`` repr, ``…`` standing for any text) must show what the
expression gives; a comment in words is not compared.

A block that cannot run here (an install, a cluster, a sketch) is preceded
by the marker line ``<!-- not run: why -->``; the marker's reason is
required.
"""

import ast
import os
import pathlib
import re
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]
PAGES = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))
FENCE = re.compile(r"^(\s*)```(\w+)\s*$")
MARKER = re.compile(r"^\s*<!-- not run: (.+?) -->\s*$")


def blocks(page):
    """The page's (line, language, code, reason not run) blocks."""
    lines = page.read_text().split("\n")
    out, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if m:
            indent, lang = m.group(1), m.group(2)
            j = i + 1
            while not re.match(r"^\s*```\s*$", lines[j]):
                j += 1
            body = [l[len(indent):] if l.startswith(indent) else l.lstrip() for l in lines[i + 1 : j]]
            prev = next((l for l in reversed(lines[:i]) if l.strip()), "")
            skip = MARKER.match(prev)
            out.append((i + 1, lang, "\n".join(body), skip.group(1) if skip else None))
            i = j
        i += 1
    return out


def runnable(lang):
    return lang in ("python", "sh")


def test_every_block_runs_or_says_why_not():
    for page in PAGES:
        for line, lang, code, reason in blocks(page):
            if runnable(lang) and reason is not None:
                assert len(reason) > 8, f"{page.name}:{line}: the marker needs a reason"


def shown(comment):
    """The value a comment shows, when it shows one: its text up to the
    prose that follows (``: words``, ``  words``), else None."""
    c = comment.strip()
    if not c or not (c[0] in "[('\"{-" or c[0].isdigit() or re.match(r"^(True|False|None)\b|^[A-Z]\w*\(", c)):
        return None
    # The longest prefix that is balanced, cut before prose.
    depth, quote, end = 0, None, len(c)
    for k, ch in enumerate(c):
        if quote:
            if ch == quote:
                quote = None
            continue
        if ch in "'\"":
            quote = ch
        elif ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif depth == 0 and (c[k : k + 2] in (": ", "  ") or c[k : k + 3] == " - "):
            end = k
            break
    return c[:end].strip()


def matches(text, value):
    """Whether the repr of `value` is the text shown (``…`` any text; a
    tuple shown without its parentheses)."""
    candidates = [repr(value)]
    if isinstance(value, tuple):
        candidates.append(repr(value)[1:-1].rstrip(","))
    pattern = "^" + ".*".join(re.escape(part) for part in text.split("…")) + "$"
    return any(re.match(pattern, c, re.S) for c in candidates)


def run_python(page, line, code, ns):
    tree = ast.parse(code)
    lines = code.split("\n")
    for node in tree.body:
        src = "\n".join(lines[node.lineno - 1 : node.end_lineno])
        where = f"{page.name}:{line + node.lineno}"
        last = lines[node.end_lineno - 1]
        comment = None
        if isinstance(node, ast.Expr) and "#" in last[node.end_col_offset :]:
            comment = shown(last[node.end_col_offset :].split("#", 1)[1])
        try:
            if isinstance(node, ast.Expr):
                value = eval(compile(ast.Expression(node.value), where, "eval"), ns)
            else:
                exec(compile(ast.Module([node], []), where, "exec"), ns)
                continue
        except Exception as e:  # noqa: BLE001 - the page's reader sees it too
            pytest.fail(f"{where}: {src.strip()} raised {type(e).__name__}: {e}")
        if comment is not None:
            assert matches(comment, value), f"{where}: {src.strip()} shows {comment}, gives {value!r}"


@pytest.mark.parametrize("page", [p for p in PAGES if any(runnable(b[1]) for b in blocks(p))], ids=lambda p: p.name)
def test_the_page_runs_as_written(page, tmp_path, cli, monkeypatch):
    # Python from the repository's root, as the docs' paths say; shell
    # commands in a scratch folder that sees the repository's examples.
    monkeypatch.chdir(ROOT)
    ns = {"__name__": "__docs__"}
    for sub in ("examples", "testdata"):
        (tmp_path / sub).symlink_to(ROOT / sub)
    env = dict(os.environ, PATH=f"{pathlib.Path(cli).parent}{os.pathsep}{os.environ['PATH']}")
    for line, lang, code, reason in blocks(page):
        if not runnable(lang) or reason is not None:
            continue
        if lang == "python":
            run_python(page, line, code, ns)
        else:
            bash = shutil.which("bash")
            r = subprocess.run([bash, "-e", "-o", "pipefail", "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
            assert r.returncode == 0, f"{page.name}:{line}: {code}\nexit {r.returncode}\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}"


def test_shown_values_are_read_as_a_reader_would():
    assert shown(" ['R1', 'R2']") == "['R1', 'R2']"
    assert shown(" [(1, 0, 0)]: R1's move waits") == "[(1, 0, 0)]"
    assert shown(" robot 0's region") is None
    assert shown(" 'infeasible': the task needs two robots") == "'infeasible'"
    assert matches("['q1', 'q3'], ['q5', 'q8'], 7", (["q1", "q3"], ["q5", "q8"], 7))
    assert matches("Verification(valid=True, message='valid: …', cost=Cost(…))", "x") is False
    assert not matches("(3, 7)", (3, 8))
