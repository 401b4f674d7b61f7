#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Layering check: every #include "railnoise/<module>/..." in src/railnoise/<m>/ must be allowed
by src/railnoise/LAYERS, and no library file may include apps/.

usage: check_layers.py SRC_DIR          check the tree (exit 1 and a list of violations if any)
       check_layers.py --self-test      show that a forbidden include is caught
"""
import os
import re
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]')


def read_rules(path):
    rules = {}
    with open(path) as f:
        for n, line in enumerate(f, 1):
            text = line.split('#', 1)[0].strip()
            if not text:
                continue
            if ':' not in text:
                raise SystemExit(f"{path}:{n}: expected 'module: allowed modules', got {text!r}")
            module, allowed = text.split(':', 1)
            rules[module.strip()] = set(allowed.split())
    return rules


def violations(src_dir):
    root = os.path.join(src_dir, 'railnoise')
    rules = read_rules(os.path.join(root, 'LAYERS'))
    found = []
    for module in sorted(os.listdir(root)):
        mdir = os.path.join(root, module)
        if not os.path.isdir(mdir):
            continue
        if module not in rules:
            found.append(f"{mdir}: module '{module}' is not listed in {os.path.join(root, 'LAYERS')}")
            continue
        for d, _, files in os.walk(mdir):
            for name in sorted(files):
                if not name.endswith(('.hpp', '.cpp', '.h')):
                    continue
                path = os.path.join(d, name)
                with open(path, errors='replace') as f:
                    for n, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        inc = m.group(1)
                        if inc.startswith('apps/') or '/apps/' in inc:
                            found.append(f"{path}:{n}: includes {inc}: library code never includes apps/")
                            continue
                        parts = inc.split('/')
                        if len(parts) < 3 or parts[0] != 'railnoise':
                            continue
                        dep = parts[1]
                        header = '/'.join(parts[1:])  # an entry may name one header: config/units.hpp
                        if dep != module and dep not in rules[module] and header not in rules[module]:
                            found.append(f"{path}:{n}: {module}/ includes {inc}, but LAYERS allows {module}/ "
                                         f"only {' '.join(sorted(rules[module])) or 'nothing'}")
    return found


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        root = os.path.join(tmp, 'railnoise')
        for m in ('core', 'acoustics', 'dynamics'):
            os.makedirs(os.path.join(root, m))
        with open(os.path.join(root, 'LAYERS'), 'w') as f:
            f.write('core:\nacoustics: core\ndynamics: core\n')
        with open(os.path.join(root, 'acoustics', 'ok.hpp'), 'w') as f:
            f.write('#include "railnoise/core/error.hpp"\n#include <vector>\n')
        assert violations(tmp) == [], violations(tmp)
        with open(os.path.join(root, 'acoustics', 'bad.cpp'), 'w') as f:
            f.write('// sound\n#include "railnoise/dynamics/interaction.hpp"\n')
        v = violations(tmp)
        assert len(v) == 1 and 'bad.cpp:2' in v[0] and 'acoustics/ includes railnoise/dynamics' in v[0], v
        os.makedirs(os.path.join(root, 'newmodule'))
        assert any("'newmodule' is not listed" in x for x in violations(tmp))
    print('self-test: a forbidden include and an unlisted module are reported')
    return 0


def main():
    if sys.argv[1:] == ['--self-test']:
        return self_test()
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    found = violations(sys.argv[1])
    for v in found:
        print(v)
    print(f"layering: {len(found)} violation(s)")
    return 1 if found else 0


if __name__ == '__main__':
    sys.exit(main())
