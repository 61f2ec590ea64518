"""A reader for the OpenFOAM dictionaries the project writes (statistics
summaries, schedules): entries 'key value;', sub-dictionaries, lists
'N ( ... )' and 'N { v }', nested lists, comments. Values become floats,
words (str) and Python lists/dicts. Not a full OpenFOAM parser: no macros,
no #include, no regular-expression keys. An inline '#eval{ ... }' (as in a
case's caseParameters) is not evaluated: its value reads as its text."""

import re

TOKEN = re.compile(r'"[^"]*"|[(){};]|[^\s(){};"]+')


class FoamDictError(ValueError):
    pass


def _tokens(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    # one quoted token, so that its braces do not open a dictionary
    text = re.sub(r"#eval\s*\{[^{}\"]*\}", lambda m: '"' + " ".join(m.group(0).split()) + '"', text)
    return TOKEN.findall(text)


def _number(token):
    try:
        return float(token)
    except ValueError:
        return None


def _value(tokens, i, path):
    """Parse one value starting at tokens[i]; returns (value, next index)."""
    t = tokens[i]
    if t == "(":
        items, i = [], i + 1
        while tokens[i] != ")":
            v, i = _value(tokens, i, path)
            items.append(v)
        return items, i + 1
    if t == "{":
        return _dict(tokens, i + 1, path, closing="}")
    n = _number(t)
    if n is not None and i + 1 < len(tokens) and tokens[i + 1] in ("(", "{") and n == int(n):
        if tokens[i + 1] == "(":
            items, j = _value(tokens, i + 1, path)
            if len(items) != int(n):
                raise FoamDictError(f"{path}: list announces {int(n)} items, has {len(items)}")
            return items, j
        # uniform list N { v }
        v, j = _value(tokens, i + 2, path)
        if tokens[j] != "}":
            raise FoamDictError(f"{path}: malformed uniform list")
        return [v] * int(n), j + 1
    return (n if n is not None else t.strip('"')), i + 1


def _dict(tokens, i, path, closing=None):
    d = {}
    while i < len(tokens):
        t = tokens[i]
        if t == closing:
            return d, i + 1
        key = t.strip('"')
        if i + 1 < len(tokens) and tokens[i + 1] == "{":
            d[key], i = _dict(tokens, i + 2, f"{path}/{key}", closing="}")
            continue
        values, i = [], i + 1
        while i < len(tokens) and tokens[i] != ";":
            v, i = _value(tokens, i, f"{path}/{key}")
            values.append(v)
        if i >= len(tokens):
            raise FoamDictError(f"{path}: entry {key} has no closing ';'")
        d[key] = values[0] if len(values) == 1 else values
        i += 1
    if closing:
        raise FoamDictError(f"{path}: missing '{closing}'")
    return d, i


def read(path):
    """The dictionary in the file at path (FoamFile header dropped)."""
    with open(path) as f:
        tokens = _tokens(f.read())
    d, _ = _dict(tokens, 0, str(path))
    d.pop("FoamFile", None)
    return d


def format_value(v, indent=""):
    if isinstance(v, dict):
        inner = indent + "    "
        body = "".join(f"{inner}{k:<19} {format_value(x, inner)};\n" if not isinstance(x, dict)
                       else f"{inner}{k}\n{inner}{format_value(x, inner)}\n" for k, x in v.items())
        return "{\n" + body + indent + "}"
    if isinstance(v, (list, tuple)):
        if v and isinstance(v[0], (list, tuple)):
            inner = indent + "    "
            return "(\n" + "".join(f"{inner}{format_value(r, inner)}\n" for r in v) + indent + ")"
        return "(" + " ".join(format_value(x) for x in v) + ")"
    if isinstance(v, float):
        return f"{v:.10g}"
    return str(v)
