# sim: see the folder's sources.
