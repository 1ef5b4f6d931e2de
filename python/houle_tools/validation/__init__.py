"""The validation drivers (docs/validation/): `houle validate NAME` runs the module NAME of this
package (NAME with '-' read as '_'), e.g. `houle validate wave-flume` runs wave_flume."""
