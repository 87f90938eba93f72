"""Receding-horizon control: the continuation/GMRES solver and the tether problem."""
