# install rules (filled in later)
