hop.deg(0/0)
