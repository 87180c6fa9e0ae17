# sharp_emu: see issue tracker; populated by its module.
