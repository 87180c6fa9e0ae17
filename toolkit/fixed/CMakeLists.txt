# sharp_fixed: see issue tracker; populated by its module.
