#!/usr/bin/python3
"""check_tables.py FILE... : every file loads with pandas.read_csv(f) and (unless --pandas-only)
numpy.genfromtxt(f, delimiter=",", names=True, dtype=None, encoding=None), both with their
defaults (docs/outputs.md "Tables"). Prints one JSON line per file: its name, pandas' columns, the
row count and genfromtxt's column count; exits 1 on the first file that does not load or whose
two readings disagree on the number of rows or columns. Run by tests/test_tables.cpp."""
import json
import sys
import warnings

import numpy as np
import pandas as pd

args = sys.argv[1:]
pandas_only = "--pandas-only" in args
files = [a for a in args if a != "--pandas-only"]
for f in files:
    try:
        df = pd.read_csv(f)
        out = {"file": f, "columns": [str(c) for c in df.columns], "rows": len(df)}
        if any(str(c).startswith("#") or str(c).startswith("Unnamed") for c in df.columns):
            raise ValueError(f"pandas found a column named {list(df.columns)!r}")
        if not pandas_only:
            with warnings.catch_warnings():
                warnings.simplefilter("error")  # genfromtxt warns on an empty file instead of failing
                a = np.genfromtxt(f, delimiter=",", names=True, dtype=None, encoding=None)
            a = np.atleast_1d(a)
            out["genfromtxt_columns"] = len(a.dtype.names)
            if len(a.dtype.names) != len(df.columns) or len(a) != len(df):
                raise ValueError(f"genfromtxt read {len(a.dtype.names)} columns and {len(a)} rows, pandas "
                                 f"{len(df.columns)} and {len(df)}")
    except Exception as e:  # noqa: BLE001 - report which file and why
        print(f"check_tables.py: {f}: {type(e).__name__}: {e}", file=sys.stderr)
        sys.exit(1)
    print(json.dumps(out))
