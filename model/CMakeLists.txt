# model: see the folder's sources.
