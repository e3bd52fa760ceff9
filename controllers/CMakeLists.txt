# controllers: filled in by its issue.
