# the fxr command
