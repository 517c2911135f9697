hop.deg('x')
