hop.slipic{k = 0}
