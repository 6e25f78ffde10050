# The discrete-element silo (issue: dem). Depends on nothing else of ours.
anomdiff_module(dem)
