"""Measurement of ring wear: radioactive-ion-implantation (RII) sensitivity (MSU thesis, app. A)."""
