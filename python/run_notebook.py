"""Executes a notebook with nbclient (the CTest test `notebook`) and fails on any cell's error:
the cells assert what they show. Usage: run_notebook.py NOTEBOOK.ipynb"""
import sys
import time

import nbformat
from nbclient import NotebookClient


def main(path):
    notebook = nbformat.read(path, as_version=4)
    start = time.monotonic()
    NotebookClient(notebook, timeout=120, kernel_name="python3").execute()
    print(f"{path}: {len(notebook.cells)} cells executed in {time.monotonic() - start:.1f} s")


if __name__ == "__main__":
    main(sys.argv[1])
