#!/usr/bin/env python3
"""Lists the C++ functions longer than N lines (default 80) under the given directories (default
lib, app, ros, examples) and exits 1 if there is any. A brace matcher: a '{' that closes a
statement that looks like a function signature (has '(' and no ';', is not a control keyword,
class, struct, namespace or enum) starts a function, lambdas inside it count towards it, and
comments and strings are stripped first. Usage: scripts/check_function_length.py [N [DIR ...]]"""
import re, sys, pathlib
N = int(sys.argv[1]) if len(sys.argv) > 1 else 80
roots = sys.argv[2:] or ['lib', 'app', 'ros', 'examples']
def strip(src):
    out = []; i = 0; n = len(src)
    while i < n:
        c = src[i]
        if src.startswith('//', i):
            j = src.find('\n', i); i = n if j < 0 else j; continue
        if src.startswith('/*', i):
            j = src.find('*/', i + 2); seg = src[i:j + 2]; out.append('\n' * seg.count('\n')); i = j + 2; continue
        if src.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', src[i:]); d = m.group(1); j = src.find(')' + d + '"', i); seg = src[i:j]; out.append('""' + '\n' * seg.count('\n')); i = j + len(d) + 2; continue
        if c == '"' or (c == "'" and not (i > 0 and src[i-1].isalnum())):
            q = c; j = i + 1
            while j < n and src[j] != q:
                j += 2 if src[j] == '\\' else 1
            out.append(q + q); i = j + 1; continue
        out.append(c); i += 1
    return ''.join(out)
kw = re.compile(r'^\s*(if|for|while|switch|catch|do|else|try|namespace|class|struct|enum|union)\b')
res = []
for root in roots:
    for p in sorted(pathlib.Path(root).rglob('*')):
        if p.suffix not in ('.cpp', '.hpp', '.h', '.cc'): continue
        s = strip(p.read_text(errors='replace'))
        depth = 0; stack = []; line = 1; stmt = ''; stmt_line = 1
        for ch in s:
            if ch == '\n': line += 1
            if ch == '{':
                st = stmt.strip()
                isfunc = '(' in st and not kw.match(st) and not re.search(r'\b(class|struct|namespace|enum)\b', st.split('(')[0]) and not st.endswith('=') and not re.search(r'\]\s*\(.*\)\s*(mutable\s*)?(->.*)?$', st)
                infunc = any(f for f, _, _ in stack)
                stack.append((isfunc and not infunc, line, st.split('\n')[-1][:90] if st else ''))
                stmt = ''; continue
            if ch == '}':
                if stack:
                    f, l0, name = stack.pop()
                    if f and line - l0 + 1 > N:
                        res.append((line - l0 + 1, f'{p}:{l0}', name))
                stmt = ''; continue
            if ch == ';': stmt = ''; continue
            stmt += ch
for n, loc, name in sorted(res, reverse=True):
    print(f'{n:5d}  {loc}  {name.strip()}')
print(f'check_function_length.py: {len(res)} functions over {N} lines')
sys.exit(1 if res else 0)
