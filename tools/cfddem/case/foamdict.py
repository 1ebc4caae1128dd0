"""A reader for OpenFOAM dictionary files (the subset case files use).

    entries     keyword value ... ;       keyword { ... }
    values      words, numbers, "strings", lists ( ... ) (nested), dimensions [ ... ]
    comments    // to the end of the line, /* ... */

read(path) returns an ordered dict {keyword: Entry}; an Entry keeps its tokens (or, for a
sub-dictionary, its dict) and the line it starts on, so that errors can name the file,
the line and the entry.  The FoamFile header is dropped.  `#include` and `$macro` are
not expanded: a file that uses them is reported, not half-read.
"""
import os
import re


class DictError(Exception):
    """a syntax error or a bad entry: 'file:line: entry 'key': what'"""


class Entry:
    def __init__(self, key, value, line, path):
        self.key, self.value, self.line, self.path = key, value, line, path

    def where(self):
        return f"{self.path}:{self.line}: entry '{self.key}'"

    def __repr__(self):
        return f"Entry({self.key!r}, {self.value!r}, line {self.line})"


_TOKEN = re.compile(r'"(?:[^"\\]|\\.)*"|[(){};\[\]]|[^\s(){};\[\]"]+')


def _tokens(text, path):
    """(token, line) pairs, comments removed"""
    out = []
    i, line, n = 0, 1, len(text)
    while i < n:
        c = text[i]
        if c == "\n":
            line += 1
            i += 1
        elif c.isspace():
            i += 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            if j < 0:
                raise DictError(f"{path}:{line}: unterminated /* comment")
            line += text.count("\n", i, j)
            i = j + 2
        else:
            m = _TOKEN.match(text, i)
            if m is None:
                raise DictError(f"{path}:{line}: unterminated string")
            tok = m.group(0)
            if not tok.startswith('"'):
                # a word ends where a comment starts (value;//comment is common)
                for mark in ("//", "/*"):
                    k = tok.find(mark)
                    if k > 0:
                        tok = tok[:k]
            out.append((tok, line))
            line += tok.count("\n")
            i += len(tok)
    return out


def tokens(text, path):
    """the (token, line) pairs of a dictionary file's text, comments removed"""
    return _tokens(text, path)


def _parse_block(toks, pos, path, closing):
    """entries up to the closing '}' (or the end of the file): (dict, next position)"""
    entries = {}
    while pos < len(toks):
        tok, line = toks[pos]
        if tok == closing:
            return entries, pos + 1
        if tok in "(){};[]":
            raise DictError(f"{path}:{line}: unexpected '{tok}' where a keyword was expected")
        if tok.startswith("#") or tok.startswith("$"):
            raise DictError(f"{path}:{line}: '{tok}': directives and macros are not supported in this file")
        key = tok.strip('"')
        pos += 1
        if pos < len(toks) and toks[pos][0] == "{":
            sub, pos = _parse_block(toks, pos + 1, path, "}")
            entries[key] = Entry(key, sub, line, path)
            continue
        value, depth = [], 0
        while True:
            if pos >= len(toks):
                raise DictError(f"{path}:{line}: entry '{key}' has no closing ';'")
            t = toks[pos][0]
            pos += 1
            if t in "([" or (t == "{" and depth > 0):      # a list may hold dictionaries
                depth += 1
            elif t in ")]" or (t == "}" and depth > 0):
                depth -= 1
                if depth < 0:
                    raise DictError(f"{path}:{toks[pos-1][1]}: entry '{key}': unbalanced '{t}'")
            elif t == ";" and depth == 0:
                break
            elif t in "{}":
                raise DictError(f"{path}:{toks[pos-1][1]}: entry '{key}': unexpected '{t}'")
            value.append(t)
        if depth != 0:
            raise DictError(f"{path}:{line}: entry '{key}': unbalanced brackets")
        if key in entries:
            raise DictError(f"{path}:{line}: entry '{key}' given twice (also on line {entries[key].line})")
        entries[key] = Entry(key, value, line, path)
    if closing == "}":
        raise DictError(f"{path}: a '{{' is not closed")
    return entries, pos


def read(path):
    """the entries of an OpenFOAM dictionary file (FoamFile header dropped)"""
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        raise DictError(f"{path}: cannot read ({e.strerror})")
    entries, _ = _parse_block(_tokens(text, path), 0, path, None)
    entries.pop("FoamFile", None)
    return entries


def numbers(tokens):
    """a list of numbers from the tokens of '(a b c)' or 'a'; ValueError if not numbers"""
    t = [x for x in tokens if x not in "()"]
    return [float(x) for x in t]


def time_folders(case):
    """the case's time folder names, in time order (0, 0.1, 1e-05, ...: names that are numbers)"""
    out = []
    for d in os.listdir(case):
        try:
            out.append((float(d), d))
        except ValueError:
            pass
    return [d for _, d in sorted(out)]
