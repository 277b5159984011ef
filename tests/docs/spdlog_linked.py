#!/usr/bin/python3
"""Every library under lib/ whose sources use spdlog links spdlog::spdlog.

Debian's spdlog is a compiled library; a translation unit that includes its headers without the
target's compile definitions builds spdlog header-only, with a registry of its own: its lines
then ignore the logger the app sets up (the pattern, and --quiet / --verbose). The front's
closure progress lines did so until 2026-12-20 ("[2026-... ] [info] front: closing gaps" under
-q). Usage: spdlog_linked.py ROOT
"""
import os
import re
import sys

root = sys.argv[1]
problems = []
lib = os.path.join(root, "lib")
for name in sorted(os.listdir(lib)):
    folder = os.path.join(lib, name)
    cmake = os.path.join(folder, "CMakeLists.txt")
    if not os.path.isfile(cmake):
        continue
    users = []
    for dirpath, _, files in os.walk(folder):
        for f in files:
            if f.endswith((".cpp", ".hpp")):
                path = os.path.join(dirpath, f)
                if re.search(r'#include\s*<spdlog/', open(path, encoding="utf-8").read()):
                    users.append(os.path.relpath(path, root))
    if users and "spdlog::spdlog" not in open(cmake, encoding="utf-8").read():
        problems.append(f"lib/{name}/CMakeLists.txt does not link spdlog::spdlog, but {', '.join(users)} include spdlog")
for p in problems:
    print(p)
sys.exit(1 if problems else 0)
