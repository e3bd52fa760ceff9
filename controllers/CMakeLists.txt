# controllers: see the folder's sources.
