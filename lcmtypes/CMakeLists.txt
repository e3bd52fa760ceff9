# lcmtypes: filled in by its issue.
