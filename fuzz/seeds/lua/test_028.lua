hop.leg{knee = 'sideways'}
