#pragma once
// A core header outside every folder: the layering check must refuse it. Not compiled.
