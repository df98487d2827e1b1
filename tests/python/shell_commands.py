"""The external commands a shell text runs, read statically (tests/python/test_setup.py).

Not a shell parser: a tokenizer (shlex, with the shell's operators) and a walk over command
positions that knows what this project's recipes and scripts use — keywords, builtins, `case`
patterns, assignments and array literals (`LIMIT=(timeout 300)` … `"${LIMIT[@]}" wine …`),
functions defined in the text, redirections, arithmetic, `$( … )` (also inside double quotes),
here-documents (their bodies are skipped), the wrappers `timeout`, `env`, `exec`, `time`, and
`command -v NAME` (NAME counts: the text looks for it). A command whose name is a variable is not
seen, unless the variable is an array literal of the same text.
"""

from __future__ import annotations

import re
import shlex

KEYWORDS = {"if", "then", "else", "elif", "fi", "while", "until", "do", "done", "!", "{", "}",
            "[[", "]]", "time", "esac", "in"}
BUILTINS = {"[", "test", "echo", "printf", "cd", "exit", "return", "set", "unset", "export",
            "local", "declare", "readonly", "shift", "read", "true", "false", "eval", "source",
            ".", "trap", "wait", "type", "break", "continue", ":", "umask", "ulimit", "hash",
            "getopts", "let", "pwd", "kill", "command", "exec"}
OPERATORS = [";;", "&&", "||", "|&", ">>", "<<<", "<<", ">&", "<&", "&>", "((", "))", ";", "|",
             "&", "(", ")", "<", ">"]
SEPARATORS = {";", ";;", "&&", "||", "|", "|&", "&", "("}
REDIRECTS = {">>", "<<<", "<<", ">&", "<&", "&>", "<", ">"}
ASSIGNMENT = re.compile(r"[A-Za-z_]\w*(\[[^]]*\])?\+?=")
ARRAY_REF = re.compile(r"\$\{?(\w+)(?:\[[@*]\])?\}?")


def _strip_heredocs(text: str) -> str:
    out, end = [], None
    for line in text.splitlines():
        if end is not None:
            if line.strip() == end:
                end = None
            continue
        out.append(line)
        m = re.search(r"<<-?\s*['\"]?(\w+)['\"]?", line)
        if m and "<<<" not in line:
            end = m.group(1)
    return "\n".join(out)


def _normalise(text: str) -> str:
    """Line continuations joined; outside quotes: comments dropped, newlines made `;`, the
    blanks inside `${ … }` made `_`."""
    text = _strip_heredocs(text).replace("\\\n", " ")
    out, quote, i = [], None, 0
    while i < len(text):
        c = text[i]
        if quote == "'":
            quote = None if c == "'" else quote
        elif c == "\\":
            out.append(text[i:i + 2])
            i += 2
            continue
        elif quote == '"':
            quote = None if c == '"' else quote
        elif c in "'\"":
            quote = c
        elif text.startswith("${", i) and quote is None:  # ${NAME:-a b}: one word
            j = text.find("}", i)
            out.append(re.sub(r"\s", "_", text[i:j + 1]))
            i = j + 1
            continue
        elif c == "#" and (not out or out[-1][-1:] in " \t\n;&|()"):
            while i < len(text) and text[i] != "\n":
                i += 1
            continue
        elif c == "\n":
            c = " ; "
        out.append(c)
        i += 1
    return "".join(out)


def _split_operators(punct: str) -> list[str]:
    ops, i = [], 0
    while i < len(punct):
        op = next(o for o in OPERATORS if punct.startswith(o, i))
        ops.append(op)
        i += len(op)
    return ops


def _tokens(text: str) -> list[tuple[str, str]]:
    """("op", operator) and ("word", word) pairs."""
    lex = shlex.shlex(_normalise(text), posix=True, punctuation_chars=True)
    lex.whitespace_split = True
    lex.commenters = ""
    out = []
    for tok in lex:
        if tok and all(ch in "();<>|&" for ch in tok):
            out.extend(("op", op) for op in _split_operators(tok))
        else:
            out.append(("word", tok))
    return out


def _substitutions(word: str) -> list[str]:
    """The texts of the `$( … )` in a word (not `$(( … ))`)."""
    found, i = [], 0
    while (i := word.find("$(", i)) >= 0:
        start = i + 2
        depth, j = 1, start
        while j < len(word) and depth:
            depth += {"(": 1, ")": -1}.get(word[j], 0)
            j += 1
        if not word.startswith("(", start):
            found.append(word[start:j - 1])
        i = j
    return found


def commands(text: str) -> tuple[set[str], set[str]]:
    """(the commands the text runs or looks for, the functions it defines)."""
    found: set[str] = set()
    functions: set[str] = set()
    arrays: dict[str, list[str]] = {}
    _walk(_tokens(text), found, functions, arrays)
    return found - functions, functions


def _walk(toks, found, functions, arrays) -> None:
    expect = True      # at a command position
    in_case = False    # inside case … esac
    pattern = False    # reading a case pattern (up to its ")")
    wrapper = None     # "timeout": the next plain word is its duration
    i = 0
    while i < len(toks):
        kind, tok = toks[i]
        nxt = toks[i + 1] if i + 1 < len(toks) else ("", "")
        i += 1
        if kind == "op":
            if tok == "((":  # arithmetic: no commands in it
                depth = 1
                while i < len(toks) and depth:
                    depth += {"((": 1, "))": -1}.get(toks[i][1], 0) if toks[i][0] == "op" else 0
                    i += 1
            elif tok in REDIRECTS:
                i += nxt[0] == "word"
            elif tok == ")" and pattern:
                pattern, expect = False, True
            elif tok == ";;" and in_case:
                pattern, expect = True, False
            elif tok in SEPARATORS:
                expect = not pattern
            continue
        for sub in _substitutions(tok):
            _walk(_tokens(sub), found, functions, arrays)
        if pattern:
            if tok == "esac":
                in_case = pattern = False
            continue
        if not expect:
            continue
        if ASSIGNMENT.match(tok):
            if tok.endswith("=") and nxt == ("op", "("):  # NAME=( … ): an array literal
                j = i + 1
                while j < len(toks) and toks[j] != ("op", ")"):
                    j += 1
                name = tok.rstrip("=+")
                arrays[name] = arrays.get(name, []) + [w for k, w in toks[i + 1:j] if k == "word"]
                i = j + 1
            continue
        if tok in ("for", "select"):  # for NAME in WORDS; do
            while i < len(toks) and toks[i] != ("op", ";") and toks[i] != ("word", "do"):
                i += 1
            continue
        if tok == "case":
            i += 2  # the subject and `in`
            in_case, pattern = True, True
            continue
        if tok in KEYWORDS:
            continue
        if nxt == ("op", "(") and i + 1 < len(toks) and toks[i + 1] == ("op", ")"):
            functions.add(tok)
            i += 2
            continue
        m = ARRAY_REF.fullmatch(tok)
        if m and m.group(1) in arrays:
            toks[i:i] = [("word", w) for w in arrays[m.group(1)]]
            continue
        if tok.startswith("$"):
            expect = False
            continue
        if wrapper == "timeout":  # its options, its duration, then the command
            if not tok.startswith("-"):
                wrapper = None
            continue
        if tok == "command":
            if nxt == ("word", "-v"):
                i += 1
                while i < len(toks) and toks[i][0] == "word":
                    if not toks[i][1].startswith("$"):
                        found.add(toks[i][1])
                    i += 1
                expect = False
            continue
        if tok in ("exec", "time"):
            continue
        if tok == "env":
            while i < len(toks) and toks[i][0] == "word" and (
                    ASSIGNMENT.match(toks[i][1]) or toks[i][1].startswith("-")):
                i += 1
            found.add(tok)
            continue
        if tok not in BUILTINS:
            found.add(tok)
        if tok == "timeout":
            wrapper = "timeout"
            continue
        expect = False
