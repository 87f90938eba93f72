"""Figures: study tables (plain JSON dicts) in, matplotlib figures out.  No numerics here."""
