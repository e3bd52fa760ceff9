# lcmtypes: see the folder's sources.
