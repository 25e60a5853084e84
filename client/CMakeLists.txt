# client/: the meshswap command line.
