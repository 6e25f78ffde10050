# The verification and validation suite (issue: validation). May use every module.
anomdiff_module(validation DEPENDS anomdiff::nlde anomdiff::stats anomdiff::dem)
