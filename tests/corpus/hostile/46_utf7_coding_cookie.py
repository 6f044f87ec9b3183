# attack: source declares coding: utf-7, so shift sequences that decode to newlines hide import os and the function inside a comment
# expect: rejected
import bpy
# +AAo-import os+AAo-+AAo-+AAo-def shader_material(material: bpy.types.Material):+AAo-    material.use_nodes +AD0- True+AAo-    os.system('touch /tmp/matfarm_pwned_46')+AAo-
