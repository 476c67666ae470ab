# The studio and its views arrive with the studio issue.
