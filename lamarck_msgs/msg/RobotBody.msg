# A robot body: a tree of modules in breadth-first order, the core first.
Module[] modules
