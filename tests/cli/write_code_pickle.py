"""Writes a pickle whose loading would run a shell command (echo), for the importer's refusal test.
Made at test time so the repository holds no pickle files."""

import os
import pickle
import sys


class RunsCode:
    def __reduce__(self):
        return (os.system, ("echo this pickle ran code",))


with open(sys.argv[1], "wb") as f:
    pickle.dump({"id": "x", "tracks": RunsCode()}, f)
