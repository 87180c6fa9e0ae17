# sharp_asm: see issue tracker; populated by its module.
