hop.slipic{leg = 5}
