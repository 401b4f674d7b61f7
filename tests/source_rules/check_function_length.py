#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Function length check: no function body in the tree is longer than LIMIT lines (from the line
of its opening brace to the line of its closing brace). Lambdas and local classes count towards
the function that holds them.

usage: check_function_length.py DIR [LIMIT]     (LIMIT defaults to 80)
       check_function_length.py --self-test
"""
import os
import re
import sys
import tempfile

SCOPE = re.compile(r'\b(namespace|struct|class|union|enum)\b[^;()]*$')


def strip(src):
    """Source with comments, string and character literals blanked (newlines kept)."""
    out, i, n = [], 0, len(src)
    while i < n:
        if src.startswith('//', i):
            j = src.find('\n', i)
            i = n if j < 0 else j
            continue
        if src.startswith('/*', i):
            j = src.find('*/', i + 2)
            j = n if j < 0 else j + 2
            out.append('\n' * src.count('\n', i, j))
            i = j
            continue
        m = re.match(r'R"([^(]*)\(', src[i:i + 20]) if src.startswith('R"', i) else None
        if m:
            end = ')' + m.group(1) + '"'
            j = src.find(end, i)
            j = n if j < 0 else j + len(end)
            out.append('""' + '\n' * src.count('\n', i, j))
            i = j
            continue
        c = src[i]
        if c == '"' or (c == "'" and not (i > 0 and src[i - 1].isalnum())):
            j = i + 1
            while j < n and src[j] != c:
                j += 2 if src[j] == '\\' else 1
            out.append(c + c)
            i = j + 1
            continue
        out.append(c)
        i += 1
    return ''.join(out)


def functions(text):
    """(length, first line, header) of every function body in C++ source text."""
    s = strip(text)
    stack, found, line, last = [], [], 1, 0
    for i, c in enumerate(s):
        if c == '\n':
            line += 1
        elif c == '{':
            head = s[last:i].strip()
            if any(k == 'f' for k, _, _ in stack):
                kind = 'b'  # a block, lambda or local class inside a function
            elif SCOPE.search(head) or head.endswith('extern "C"') or head.endswith('extern ""'):
                kind = 's'
            elif head == '' or head.endswith(('=', ',', '{', '(', 'return')):
                kind = 'b'  # an initialiser
            else:
                kind = 'f'
            stack.append((kind, line, head.split('\n')[-1][:100]))
            last = i + 1
        elif c == '}':
            if stack:
                kind, first, head = stack.pop()
                if kind == 'f':
                    found.append((line - first + 1, first, head))
            last = i + 1
        elif c == ';':
            last = i + 1
    return found


def too_long(root, limit):
    out = []
    for d, _, files in os.walk(root):
        for name in sorted(files):
            if name.endswith(('.cpp', '.hpp', '.h')):
                path = os.path.join(d, name)
                with open(path, errors='replace') as f:
                    for length, first, head in functions(f.read()):
                        if length > limit:
                            out.append(f"{path}:{first}: {length} lines (limit {limit}): {head}")
    return sorted(out)


def self_test():
    body = '\n'.join(f'  x += {i};' for i in range(85))
    src = ('namespace a {\nstruct S { int f() { return 1; } };\n'
           'int short_one() {\n  auto l = [] { return 2; };\n  return l();\n}\n'
           f'int long_one(int x) {{\n{body}\n  return x;\n}}\n'
           'const char* s = "{ not a brace";\n}  // namespace a\n')
    found = functions(src)
    lengths = sorted(n for n, _, _ in found)
    assert lengths == [1, 4, 88], found
    with tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(tmp, 'x.cpp'), 'w') as f:
            f.write(src)
        v = too_long(tmp, 80)
        assert len(v) == 1 and 'long_one' in v[0] and '88 lines' in v[0], v
    print('self-test: an 88-line function is reported, short ones, lambdas and strings are not')
    return 0


def main():
    if sys.argv[1:] == ['--self-test']:
        return self_test()
    if len(sys.argv) not in (2, 3):
        print(__doc__)
        return 2
    limit = int(sys.argv[2]) if len(sys.argv) == 3 else 80
    found = too_long(sys.argv[1], limit)
    for v in found:
        print(v)
    print(f"function length: {len(found)} function(s) over {limit} lines")
    return 1 if found else 0


if __name__ == '__main__':
    sys.exit(main())
